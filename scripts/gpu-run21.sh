#!/usr/bin/env bash
# Run 21: thin walls with one wall-flag fetch per level (crossing test and moves share it): Sponza at 1080p and
# 256^3, static and full dynamic frames, thinWalls off and on, twice each. Writes $OUT/run21.txt.
set -u
out=${OUT:-out}
log=$out/run21.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxel walls|cone tracing|sum of"
r() { echo "=== $*" >> "$log"; timeout 90 .gpu/run lucent render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
dyn="$S --frames 12 --width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
static="$S --frames 12 --width 1920 --height 1080 --set cone.downsample=2 --set voxel.resolution=256"
for i in 1 2; do
  r $static -o /tmp/x.png
  r $static --set voxel.thinWalls=true -o /tmp/x.png
  r $dyn -o /tmp/x.png
  r $dyn --set voxel.thinWalls=true -o /tmp/x.png
done
echo "=== done" >> "$log"
