#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 15): the compute rasterizer for the visibility buffer
# (render.rasterizer = compute, the new default) against the hardware rasterizer, Sponza's full dynamic frame at
# 1080p and 256^3, then the visibility pass alone (GI off) at 720p, 1080p and 4K, and the two paths' images compared.
# Writes $OUT/run15.txt and the images.
set -u
out=${OUT:-out}
log=$out/run15.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|dropped|sum of|compute rasterizer"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 12 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
for k in 1 2; do
  r .gpu/run lucent render $vox --set render.rasterizer=hardware -o $out/frame_hw.png
  r .gpu/run lucent render $vox -o $out/frame_cs.png
done
for size in "1280 720" "1920 1080" "3840 2160"; do
  set -- $size
  for ras in hardware compute; do
    r .gpu/run lucent render $S --width $1 --height $2 --frames 12 --set voxel.enabled=false --set render.rasterizer=$ras -o $out/direct_${ras}_$1.exr
  done
done
.gpu/run lucent compare $out/direct_compute_1920.exr $out/direct_hardware_1920.exr >> "$log" 2>&1
.gpu/run lucent compare $out/frame_cs.png $out/frame_hw.png >> "$log" 2>&1
rm -f $out/direct_*_1280.exr $out/direct_*_3840.exr
