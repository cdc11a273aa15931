#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 10): the visibility pass with the id packed in 32 bits
# (render.visibilityPacking, default) against 64 bits, Sponza at 1080p (full dynamic frame, 256^3) and 4K (GI off).
# Writes $OUT/run10.txt.
set -u
out=${OUT:-out}
log=$out/run10.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
r() { echo "=== $*" >> "$log"; timeout 60 "$@" -o /tmp/x.png 2>&1 | grep -E "voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of" >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 8 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
r .gpu/run lucent render $vox
r .gpu/run lucent render $vox --set render.visibilityPacking=false
r .gpu/run lucent render $S --width 3840 --height 2160 --frames 6 --set voxel.enabled=false
