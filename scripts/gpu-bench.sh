#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (see docs/BENCHMARKS.md): every configuration docs/BENCHMARKS.md reports, each a
# `lucent render` of 32 frames whose per-pass GPU times are medians. Appends everything to $OUT/bench.txt.
set -u
out=${OUT:-out}/bench.txt
S=.scenes/sponza/Sponza.gltf
run() {  # run LABEL ARGS...
  local label=$1; shift
  echo "=== $label: lucent render $*" >> "$out"
  .gpu/run lucent render --frames 32 "$@" >> "$out" 2>&1
  echo >> "$out"
}
dyn="--set shadow.updateEveryFrame=true --set voxel.revoxelizeEveryFrame=true"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$out" 2>&1
.gpu/run lucent info >> "$out" 2>&1
run "cornell default 1080p (static)" --width 1920 --height 1080 -o "${OUT:-out}/cornell_1080.png"
run "cornell direct only 1080p, shadows every frame" --width 1920 --height 1080 --set voxel.enabled=false --set shadow.updateEveryFrame=true -o /tmp/x.png
for size in "1280 720" "1920 1080" "3840 2160"; do
  set -- $size
  run "sponza direct only ${1}x${2}, shadows every frame" $S --width $1 --height $2 --set voxel.enabled=false --set shadow.updateEveryFrame=true -o /tmp/x.png
done
run "sponza GI 256^3 1080p without depth pre-pass (static frame)" $S --width 1920 --height 1080 --set voxel.resolution=256 --set render.depthPrepass=false -o /tmp/x.png
for res in 64 128 256 512; do
  for size in "1280 720" "1920 1080"; do
    set -- $size
    run "sponza GI ${res}^3 ${1}x${2}, full dynamic frame" $S --width $1 --height $2 --set voxel.resolution=$res $dyn -o /tmp/x.png
  done
done
for mode in hardware geometry-shader; do
  run "sponza GI 256^3 1080p conservative=$mode" $S --width 1920 --height 1080 --set voxel.resolution=256 --set voxel.conservative=$mode $dyn -o /tmp/x.png
done
for res in 64 256 512; do
  run "sponza GI ${res}^3 1080p voxelizer=compute, full dynamic frame" $S --width 1920 --height 1080 --set voxel.resolution=$res --set voxel.voxelizer=compute $dyn -o /tmp/x.png
done
for d in 2 4; do
  run "sponza GI 256^3 1080p cone.downsample=$d (static frame)" $S --width 1920 --height 1080 --set voxel.resolution=256 --set cone.downsample=$d -o /tmp/x.png
done
run "sponza GI 256^3 1080p exactCoverage=false" $S --width 1920 --height 1080 --set voxel.resolution=256 --set voxel.exactCoverage=false $dyn -o /tmp/x.png
for inj in shadow-map-scatter voxel-gather; do
  run "sponza GI 256^3 1080p injection=$inj" $S --width 1920 --height 1080 --set voxel.resolution=256 --set voxel.injection=$inj $dyn -o /tmp/x.png
done
for cones in 4 6 9 16; do
  run "sponza GI 256^3 1080p cones=$cones (static frame: cone tracing only)" $S --width 1920 --height 1080 --set voxel.resolution=256 --set cone.diffuseCones=$cones -o /tmp/x.png
done
run "sponza GI 256^3 1080p two bounces, full dynamic frame" $S --width 1920 --height 1080 --set voxel.resolution=256 --set voxel.bounces=2 $dyn -o /tmp/x.png
run "sponza GI 256^3 1080p gaussian mip filter, full dynamic frame" $S --width 1920 --height 1080 --set voxel.resolution=256 --set voxel.mipFilter=gaussian $dyn -o /tmp/x.png
run "sponza GI 256^3 1080p image" $S --width 1920 --height 1080 --set voxel.resolution=256 -o "${OUT:-out}/sponza_gi_1080.png"
