#!/usr/bin/env bash
# Run 17: the compute rasterizer with LUCENT_RASTER_SMALL 32 and no texcoord loads for opaque draws (glsl-new)
# against run 16's shaders (glsl-base) and the hardware rasterizer, Sponza 1080p GI off; then the full dynamic frame
# (1080p, 256^3) with tiled and brute-force light culling (Sponza's one light is a sun). Writes $OUT/run17.txt.
set -u
out=${OUT:-out}
log=$out/run17.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of|compute rasterizer"
r() { echo "=== $1 ${*:2}" >> "$log"; LUCENT_GLSL_DIR=.gpu/glsl-$1 timeout 60 .gpu/run lucent render $S --frames 12 "${@:2}" -o /tmp/x.png 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
d="--width 1920 --height 1080 --set voxel.enabled=false"
for k in 1 2; do
  r base $d --set render.rasterizer=hardware
  r base $d
  r new64 $d
  r new $d
done
vox="--width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
for k in 1 2; do
  r new $vox
  r new $vox --set lights.culling=brute-force
done
r base $vox --set render.rasterizer=hardware
