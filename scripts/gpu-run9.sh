#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 9): the visibility G-buffer (render.gbuffer=visibility)
# against the raster G-buffer in the full dynamic frame at 1080p (256^3, compute voxelizer, cone.downsample=2), the
# two paths' Sponza images compared (default 8x anisotropic filtering), and the shadow filter at one tap (PCF radius 0;
# the default 1.5 texels now takes 9 taps). Writes $OUT/run9.txt.
set -u
out=${OUT:-out}
log=$out/run9.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
r() { echo "=== $*" >> "$log"; timeout 90 "$@" -o /tmp/x.png >> "$log" 2>&1; echo "rc $?" >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 8 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
r .gpu/run lucent render $vox --set render.gbuffer=visibility
r .gpu/run lucent render $vox
for g in raster visibility; do
  timeout 90 .gpu/run lucent render $S --width 1920 --height 1080 --set voxel.enabled=false --set render.gbuffer=$g \
    -o "$out/sponza_$g.exr" >> "$log" 2>&1
done
echo "=== compare visibility against raster" >> "$log"
timeout 120 .gpu/run lucent compare "$out/sponza_visibility.exr" "$out/sponza_raster.exr" >> "$log" 2>&1
for pcf in 0; do
  r .gpu/run lucent render $vox --set shadow.pcfRadius=$pcf
done
