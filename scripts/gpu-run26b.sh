#!/usr/bin/env bash
# Run 26b (same machine as run 26): what forward shading's remaining time with GI is. Shader copies in .exp/:
# F1 never falls back to per-fragment tracing for opaque draws; F2 has no per-fragment tracing code at all.
set -u
out=${OUT:-out}
log=$out/run26b.txt
S=.scenes/sponza/Sponza.gltf
keep="forward shading|sum of"
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256 --set render.shading=forward"
r() { echo "=== $*" >> "$log"; timeout 120 env "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
for v in F1 F2; do for i in 1 2; do r LUCENT_GLSL_DIR=.exp/glsl_$v .gpu/run lucent render $base -o /tmp/x.png; done; done
r LUCENT_GLSL_DIR=glsl .gpu/run lucent render $base --set voxel.enabled=false -o /tmp/x.png
echo "=== done" >> "$log"
