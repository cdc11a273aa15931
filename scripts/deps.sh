#!/usr/bin/env bash
# Installs the Debian 12 packages Lucent builds, runs and tests with, and only those that are missing.
# Idempotent: a second run installs nothing. Uses sudo when not run as root.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config              # build
  libepoxy-dev libegl-dev libegl1 libgl1         # GL entry points (libepoxy) and the GL/EGL loaders (libglvnd)
  libegl-mesa0 libgl1-mesa-dri libglx-mesa0      # Mesa: EGL surfaceless platform, GLX, llvmpipe for machines without a GPU
  xvfb xauth                                     # a virtual X display for the viewer test
  libglfw3-dev libglm-dev libfmt-dev             # window, math, formatting
  libtinygltf-dev nlohmann-json3-dev             # glTF import
  libopenimageio-dev                             # image decoding and PNG/EXR output
  libstb-dev libtinyexr-dev                      # image I/O for the small GPU-machine bundle (preset "gpu")
  libimgui-dev                                   # the viewer's panel
  libembree-dev                                  # ray queries of the reference path tracer (Embree 3)
  libmeshoptimizer-dev libdraco-dev              # compressed glTF geometry (EXT_meshopt_compression, KHR_draco_mesh_compression)
  libgtest-dev libgmock-dev                      # tests
  clang-format clang-tidy                        # the layout and lint checks of scripts/test (.clang-format, .clang-tidy)
  clang-14 libclang-rt-14-dev                    # libFuzzer for the fuzz targets (tests/fuzz, tests/fuzz/run)
  python3-matplotlib                             # scripts/plot_bench.py only (bench plots); no test needs it
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$package" 2>/dev/null || true)
  [[ $status == installed ]] || missing+=("$package")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

sudo=()
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "deps.sh: run as root or install sudo (missing: ${missing[*]})" >&2; exit 1; }
  sudo=(sudo)
fi
echo "deps.sh: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
