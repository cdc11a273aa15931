#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine: many-light shading on Sponza (voxel GI off, so the "deferred lighting" pass is
# culling + shading alone), brute force against tiled culling, for 256 .. 1,048,576 random point lights of 1 m range.
# Appends to $OUT/lights.txt.
set -u
out=${OUT:-out}/lights.txt
S=.scenes/sponza/Sponza.gltf
run() {
  local label=$1; shift
  echo "=== $label: lucent render $*" >> "$out"
  .gpu/run lucent render "$@" -o /tmp/x.png 2>&1 | grep -E "deferred lighting|tiled culling|g-buffer|error" >> "$out"
}
common="--set voxel.enabled=false --set lights.randomRange=1.0 --set lights.randomIntensity=2"
for n in 256 1024 4096 65536 1048576; do
  run "tiled $n lights 1920x1080" $S --width 1920 --height 1080 --frames 8 $common --set lights.randomCount=$n
  run "tiled $n lights 3840x2160" $S --width 3840 --height 2160 --frames 4 $common --set lights.randomCount=$n
done
for n in 256 1024 4096; do
  run "brute force $n lights 1920x1080" $S --width 1920 --height 1080 --frames 8 $common --set lights.randomCount=$n --set lights.culling=brute-force
done
run "brute force 65536 lights 1920x1080" $S --width 1920 --height 1080 --frames 2 $common --set lights.randomCount=65536 --set lights.culling=brute-force
for tile in 8 32; do
  run "tiled 4096 lights 1080p tile $tile" $S --width 1920 --height 1080 --frames 8 $common --set lights.randomCount=4096 --set lights.tileSize=$tile
done
