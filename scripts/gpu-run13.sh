#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 13): the group averages' merge with every slot of an
# invocation in flight at once (HEAD) against one slot after the other (LUCENT_GLSL_DIR=.gpu/glsl-base: the shaders
# of commit 0a4dd5c, copied into the bundle), 64^3 to 512^3, and 512 slots. Sponza at 1080p, full dynamic frame.
# Writes $OUT/run13.txt.
set -u
out=${OUT:-out}
log=$out/run13.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|dropped"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 10 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 -o /tmp/x.png"
base="env LUCENT_GLSL_DIR=.gpu/glsl-base"
for spec in "256 256" "256 512" "512 512" "512 256" "128 256" "256 256"; do
  set -- $spec
  r .gpu/run lucent render $vox --set voxel.resolution=$1 --set voxel.groupAverageSlots=$2
  r $base .gpu/run lucent render $vox --set voxel.resolution=$1 --set voxel.groupAverageSlots=$2
done
r .gpu/run lucent render $vox --set voxel.resolution=512 --set voxel.groupAverageSlots=0
r .gpu/run lucent render $vox --set voxel.resolution=64 --set voxel.groupAverageSlots=256
r .gpu/run lucent render $vox --set voxel.resolution=64 --set voxel.groupAverageSlots=512
r .gpu/run lucent render $vox --set voxel.resolution=256 --set shadow.pcfRadius=0.5
