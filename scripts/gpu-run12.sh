#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 12): opaque draws depth-tested before the fragment stage
# (visibility buffer and depth pre-pass), with and without chunk culling and front-to-back order; the compute
# voxelizer's group averages at 64^3 to 512^3 (repeated at 256^3: its frame-to-frame spread is wide), each with the
# albedo and normal compare-and-swap loops interleaved (HEAD) and, through LUCENT_GLSL_DIR=.gpu/glsl-base (the
# shaders of commit 8b189fa, copied into the bundle), one after the other.
# Sponza at 1080p (full dynamic frame) and 4K (GI off). Writes $OUT/run12.txt.
set -u
out=${OUT:-out}
log=$out/run12.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="shadow|voxelize|inject|mipmaps|pre-pass|g-buffer|visibility|material bins|resolve|cone|lighting|tone map|dropped"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 10 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2"
r .gpu/run lucent render $vox --set voxel.resolution=256 -o /tmp/a.exr
r .gpu/run lucent render $vox --set voxel.resolution=256 --set render.frontToBack=false -o /tmp/x.png
r .gpu/run lucent render $vox --set voxel.resolution=256 --set render.frontToBack=false --set render.frustumCulling=false -o /tmp/x.png
r .gpu/run lucent render $vox --set voxel.resolution=256 --set render.gbuffer=raster -o /tmp/r.exr
echo "=== compare visibility (a) against raster G-buffer (r)" >> "$log"
.gpu/run lucent compare /tmp/a.exr /tmp/r.exr >> "$log" 2>&1
k4="$S --width 3840 --height 2160 --frames 6 --set voxel.enabled=false -o /tmp/x.png"
r .gpu/run lucent render $k4
r .gpu/run lucent render $k4 --set render.frontToBack=false --set render.frustumCulling=false
r .gpu/run lucent render $k4 --set render.gbuffer=raster
base="env LUCENT_GLSL_DIR=.gpu/glsl-base"
for spec in "256 256" "256 0" "128 256" "64 256" "512 0" "256 256" "512 256"; do
  set -- $spec
  r .gpu/run lucent render $vox --set voxel.resolution=$1 --set voxel.groupAverageSlots=$2 -o /tmp/x.png
  r $base .gpu/run lucent render $vox --set voxel.resolution=$1 --set voxel.groupAverageSlots=$2 -o /tmp/x.png
done
