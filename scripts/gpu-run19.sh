#!/usr/bin/env bash
# Run 19: voxel.thinWalls (glsl/lib/voxel_walls.glsl) off and on, in the same call: Sponza's full dynamic frame
# (1080p, 256^3; the walls pass runs after every voxelization) and its static frame (only cone tracing runs), twice
# each; the images compared; and the two-room asset (64^3) against its reference (.gpu/two_room_leak_2vox_ref.exr,
# 160x90, 1024 spp, one bounce). Writes $OUT/run19.txt.
set -u
out=${OUT:-out}
log=$out/run19.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|voxel walls|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of|wall"
r() { echo "=== $*" >> "$log"; timeout 90 .gpu/run lucent render "$@" 2>&1 | grep -E "$keep" >> "$log"; }
dyn="$S --frames 12 --width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
static="$S --frames 12 --width 1920 --height 1080 --set cone.downsample=2 --set voxel.resolution=256"
for i in 1 2; do
  r $dyn --set voxel.thinWalls=false -o $out/dyn_off.png
  r $dyn --set voxel.thinWalls=true -o $out/dyn_on.png
  r $static --set voxel.thinWalls=false -o /tmp/s_off.png
  r $static --set voxel.thinWalls=true -o /tmp/s_on.png
done
echo "=== compare dyn_on.png dyn_off.png" >> "$log"; .gpu/run lucent compare $out/dyn_on.png $out/dyn_off.png >> "$log" 2>&1
T=assets/two_room_leak_2vox.gltf
for w in false true; do
  r $T --width 160 --height 90 --set voxel.resolution=64 --set voxel.thinWalls=$w -o $out/two_room_$w.exr
  echo "=== compare two_room_$w against the reference" >> "$log"
  .gpu/run lucent compare $out/two_room_$w.exr .gpu/two_room_leak_2vox_ref.exr >> "$log" 2>&1
done
echo "=== done" >> "$log"
