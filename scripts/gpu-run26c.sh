#!/usr/bin/env bash
# Run 26c (same machine as runs 26 and 26b): forward shading with GI after the same-surface test's tolerance went
# from 1e-5 to 1e-3 of the depth (shaders from the tree through LUCENT_GLSL_DIR), MSAA 1 and 4.
set -u
out=${OUT:-out}
log=$out/run26c.txt
S=.scenes/sponza/Sponza.gltf
keep="cone g-buffer|forward shading|sum of"
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256 --set render.shading=forward"
r() { echo "=== $*" >> "$log"; timeout 120 env "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
for i in 1 2; do r LUCENT_GLSL_DIR=glsl .gpu/run lucent render $base -o /tmp/x.png; done
r LUCENT_GLSL_DIR=glsl .gpu/run lucent render $base --set render.msaa=4 -o /tmp/x.png
echo "=== done" >> "$log"
