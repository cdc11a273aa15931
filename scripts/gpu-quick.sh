#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (see docs/BENCHMARKS.md): a short batch (~2 min) of what changed last, on Sponza at
# 1080p: binned light assignment at 1,048,576 lights (0.25 m and 1 m), the rasterizer and the compute voxelizer
# (voxel.voxelizer) at 64-512 voxels in full dynamic frames, cone.downsample 2 / 4, and a full dynamic frame with the
# compute voxelizer and cone.downsample=2. Appends to $OUT/quick.txt; scripts/gpu-bench.sh and
# scripts/gpu-bench-lights.sh are the full runs.
set -u
out=${OUT:-out}/quick.txt
S=.scenes/sponza/Sponza.gltf
common="$S --set voxel.enabled=false --set shadow.enabled=false --set lights.randomRange=1.0 --set lights.randomIntensity=2 --width 1920 --height 1080"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$out" 2>&1
r() { echo "=== $*" >> "$out"; timeout 60 "$@" -o /tmp/x.png 2>&1 | grep -E "deferred lighting|forward shading|light grid|light assignment|voxelize|inject|mipmaps|cone|sum of medians|pre-pass|g-buffer|shadow maps|tone map|error|warning|voxel stats" >> "$out"; }
echo "--- forward 65536 (baseline)" >> "$out"
r .gpu/run lucent render $common --frames 6 --set lights.randomCount=65536 --set render.shading=forward --set lights.culling=clustered
for c in tiled clustered; do for rr in 0.25 1.0; do
  sh=deferred; [[ $c == tiled ]] && sh=forward
  r .gpu/run lucent render $common --frames 4 --set lights.randomCount=1048576 --set lights.randomRange=$rr --set lights.listCapacity=67108864 --set render.shading=$sh --set lights.culling=$c
done; done
echo "--- raster voxelizer 256" >> "$out"
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set voxel.revoxelizeEveryFrame=true
for res in 64 128 256 512; do
  echo "--- compute voxelizer $res" >> "$out"
  r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=$res --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute
done
echo "--- compute voxelizer 256, 4 cones" >> "$out"
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.diffuseCones=4
for d in 2 4; do
  echo "--- cone downsample $d" >> "$out"
  r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set cone.downsample=$d
done
echo "--- full dynamic frame: compute voxelizer 256, cone downsample 2" >> "$out"
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2
