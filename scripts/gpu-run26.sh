#!/usr/bin/env bash
# Run 26: forward shading with GI after its opaque cones moved to compute (cone g-buffer pass), against cc98013's
# binary (bin/lucent-base: cones per fragment) in the same call. Sponza, 1080p, 256^3, static: deferred and forward
# with the defaults, forward with MSAA 4 and with thin walls. Writes $OUT/run26.txt.
set -u
out=${OUT:-out}
log=$out/run26.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="depth pre-pass|cone g-buffer|cone tracing|cone upsampling|forward shading|sum of"
r() { bin=$1; shift; echo "=== $bin $*" >> "$log"; timeout 120 .gpu/run "$bin" render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256"
fw="--set render.shading=forward"
r lucent $base $fw -o /tmp/x.png  # warm-up
r lucent-base $base $fw -o /tmp/x.png  # warm-up
for i in 1 2; do
  r lucent-base $base $fw -o /tmp/x.png
  r lucent $base $fw -o /tmp/x.png
  r lucent $base -o /tmp/x.png
done
r lucent $base $fw --set render.msaa=4 -o /tmp/x.png
r lucent $base $fw --set voxel.thinWalls=true -o /tmp/x.png
r lucent $base $fw --set voxel.thinWalls=true -o /tmp/x.png
echo "=== done" >> "$log"
