#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 11): the compute voxelizer's group averages
# (voxel.groupAverageSlots) and the camera passes' chunk culling and front-to-back order (render.frustumCulling,
# render.frontToBack), Sponza at 1080p (full dynamic frame, 256^3) and 4K (GI off). Writes $OUT/run11.txt.
set -u
out=${OUT:-out}
log=$out/run11.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of|dropped"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" 2>&1 | grep -E "$keep" >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 8 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2"
r .gpu/run lucent render $vox --set voxel.resolution=256 -o /tmp/a.exr
r .gpu/run lucent render $vox --set voxel.resolution=256 --set voxel.groupAverageSlots=0 -o /tmp/b.exr
r .gpu/run lucent render $vox --set voxel.resolution=256 --set render.frustumCulling=false --set render.frontToBack=false -o /tmp/c.exr
echo "=== compare group averages (a) against one write per triangle (b); culled+sorted (a) against neither (c)" >> "$log"
.gpu/run lucent compare /tmp/a.exr /tmp/b.exr >> "$log" 2>&1
.gpu/run lucent compare /tmp/a.exr /tmp/c.exr >> "$log" 2>&1
r .gpu/run lucent render $vox --set voxel.resolution=256 --set render.frustumCulling=false -o /tmp/x.png
r .gpu/run lucent render $vox --set voxel.resolution=256 --set voxel.groupAverageSlots=128 -o /tmp/x.png
r .gpu/run lucent render $vox --set voxel.resolution=256 --set voxel.groupAverageSlots=1024 -o /tmp/x.png
for res in 64 512; do
  for slots in 0 256; do
    r .gpu/run lucent render $vox --set voxel.resolution=$res --set voxel.groupAverageSlots=$slots -o /tmp/x.png
  done
done
k4="$S --width 3840 --height 2160 --frames 6 --set voxel.enabled=false -o /tmp/x.png"
r .gpu/run lucent render $k4
r .gpu/run lucent render $k4 --set render.frustumCulling=false --set render.frontToBack=false
