#!/usr/bin/env bash
# Run 23: HEAD after the thin-walls fixes (base-level clamp, crossing tests from the apex on levels 0 and 1) and
# their variants for forward shading and the second bounce. Sponza at 1080p and 256^3: cc98013 (bin/lucent-base)
# against HEAD with the defaults, static and full dynamic frames, twice each, interleaved; HEAD with thinWalls and
# with thinWalls + sceneBounds; forward shading with GI, and the second bounce, each with thinWalls off and on.
# Writes $OUT/run23.txt.
set -u
out=${OUT:-out}
log=$out/run23.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxel walls|voxel mipmaps|cone tracing|forward shading|sum of"
r() { bin=$1; shift; echo "=== $bin $*" >> "$log"; timeout 90 .gpu/run "$bin" render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256"
dyn="$base --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute"
tw="--set voxel.thinWalls=true"
r lucent $base $tw -o /tmp/x.png  # warm-up: the first process to build the variant ran slow in runs 20-22
for i in 1 2; do
  r lucent-base $base -o /tmp/x.png
  r lucent $base -o /tmp/x.png
  r lucent $base $tw -o /tmp/x.png
  r lucent $base $tw --set cone.sceneBounds=true -o /tmp/x.png
  r lucent-base $dyn -o /tmp/x.png
  r lucent $dyn -o /tmp/x.png
  r lucent $dyn $tw --set cone.sceneBounds=true -o /tmp/x.png
done
r lucent $base --set render.shading=forward -o /tmp/x.png
r lucent $base --set render.shading=forward $tw -o /tmp/x.png
r lucent $dyn --set voxel.bounces=2 -o /tmp/x.png
r lucent $dyn --set voxel.bounces=2 $tw -o /tmp/x.png
echo "=== done" >> "$log"
