#!/usr/bin/env bash
# Run 20: thin walls as cone tracing's own program variant (LUCENT_THIN_WALLS). Sponza at 1080p and 256^3, the full
# dynamic frame and the static frame, twice each: HEAD with thinWalls off and on, against HEAD's shaders with the
# cone tracing of a6e83fe (before thin walls; LUCENT_GLSL_DIR=.gpu/glsl-base). Writes $OUT/run20.txt.
set -u
out=${OUT:-out}
log=$out/run20.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|voxel walls|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of"
r() { echo "=== $*" >> "$log"; timeout 90 .gpu/run lucent render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
dyn="$S --frames 12 --width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
static="$S --frames 12 --width 1920 --height 1080 --set cone.downsample=2 --set voxel.resolution=256"
for i in 1 2; do
  echo "=== base (a6e83fe cone tracing)" >> "$log"
  LUCENT_GLSL_DIR=.gpu/glsl-base r $dyn -o $out/dyn_base.png
  r $dyn -o $out/dyn_off.png
  r $dyn --set voxel.thinWalls=true -o /tmp/on.png
  echo "=== base (a6e83fe cone tracing)" >> "$log"
  LUCENT_GLSL_DIR=.gpu/glsl-base r $static -o /tmp/x.png
  r $static -o /tmp/x.png
  r $static --set voxel.thinWalls=true -o /tmp/x.png
done
echo "=== compare dyn_off.png dyn_base.png" >> "$log"; .gpu/run lucent compare $out/dyn_off.png $out/dyn_base.png >> "$log" 2>&1
echo "=== done" >> "$log"
