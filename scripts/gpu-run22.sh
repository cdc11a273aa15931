#!/usr/bin/env bash
# Run 22: cone.sceneBounds (samples beyond the scene's bounds bring no light) and the thin-walls base-level clamp.
# Sponza at 1080p and 256^3, static and full dynamic frames: the previous commit (cc98013, bundled as
# bin/lucent-base) against this one with the defaults, then this one with sceneBounds, thinWalls and both; twice
# each, interleaved. Writes $OUT/run22.txt.
set -u
out=${OUT:-out}
log=$out/run22.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxel walls|cone tracing|sum of"
r() { bin=$1; shift; echo "=== $bin $*" >> "$log"; timeout 90 .gpu/run "$bin" render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
dyn="$S --frames 12 --width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
static="$S --frames 12 --width 1920 --height 1080 --set cone.downsample=2 --set voxel.resolution=256"
r lucent $static --set voxel.thinWalls=true -o /tmp/x.png  # warm-up: the first process to build the variant ran slow
for i in 1 2; do
  r lucent-base $static -o /tmp/x.png
  r lucent $static -o /tmp/x.png
  r lucent-base $dyn -o /tmp/x.png
  r lucent $dyn -o /tmp/x.png
  r lucent $static --set cone.sceneBounds=true -o /tmp/x.png
  r lucent $static --set voxel.thinWalls=true -o /tmp/x.png
  r lucent $static --set voxel.thinWalls=true --set cone.sceneBounds=true -o /tmp/x.png
  r lucent $dyn --set voxel.thinWalls=true --set cone.sceneBounds=true -o /tmp/x.png
done
echo "=== done" >> "$log"
