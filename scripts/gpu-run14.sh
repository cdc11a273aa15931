#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 14): HEAD's full dynamic frame (Sponza, 1080p, 256^3,
# the defaults: automatic group averages) twice, and the group averages' table at 64, 128 and 256 slots (256^3).
# Writes $OUT/run14.txt.
set -u
out=${OUT:-out}
log=$out/run14.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|dropped"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 12 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256 -o /tmp/x.png"
r .gpu/run lucent render $vox
for slots in 64 128 256 64 128; do r .gpu/run lucent render $vox --set voxel.groupAverageSlots=$slots; done
r .gpu/run lucent render $vox
