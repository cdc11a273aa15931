#!/usr/bin/env bash
# Run 18: HEAD's full dynamic frame (Sponza, 1080p, 256^3: compute rasterizer, tiled culling skipped for the sun)
# three times, against the hardware rasterizer with tiled culling forced back (run 14's frame) in the same call;
# the visibility pass at 720p and 4K both ways; the images compared. Writes $OUT/run18.txt.
set -u
out=${OUT:-out}
log=$out/run18.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of|compute rasterizer|tiled culling"
r() { echo "=== $*" >> "$log"; timeout 60 .gpu/run lucent render $S --frames 12 "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
vox="--width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
r $vox -o $out/frame_head.png
r $vox --set render.rasterizer=hardware -o $out/frame_hw.png
r $vox -o /tmp/x.png
r $vox --set render.rasterizer=hardware -o /tmp/x.png
r $vox -o /tmp/x.png
for size in "1280 720" "3840 2160"; do
  set -- $size
  r --width $1 --height $2 --set voxel.enabled=false --set render.rasterizer=hardware -o /tmp/x.png
  r --width $1 --height $2 --set voxel.enabled=false -o /tmp/x.png
done
echo "=== compare frame_head.png frame_hw.png" >> "$log"; .gpu/run lucent compare $out/frame_head.png $out/frame_hw.png >> "$log" 2>&1
