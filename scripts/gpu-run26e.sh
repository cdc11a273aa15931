#!/usr/bin/env bash
# Run 26e: forward shading with GI after the same-surface test moved to the cone g-buffer's own fragment depth
# (R32F, gl_FragCoord.z on both sides) from the depth buffer's value. Sponza, 1080p, 256^3, static, MSAA 1 and 4,
# and no GI as the floor. Writes $OUT/run26e.txt.
set -u
out=${OUT:-out}
log=$out/run26e.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="depth pre-pass|cone g-buffer|cone tracing|cone upsampling|forward shading|sum of"
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256 --set render.shading=forward"
r() { echo "=== $*" >> "$log"; timeout 120 .gpu/run lucent render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
for i in 1 2; do r $base -o /tmp/x.png; done
r $base --set render.msaa=4 -o /tmp/x.png
r $base --set voxel.enabled=false -o /tmp/x.png
echo "=== done" >> "$log"
