#!/usr/bin/env bash
# Run 15b: what the compute rasterizer spends its time on. Shader variants under .gpu/glsl-* (LUCENT_GLSL_DIR),
# Sponza 1080p, GI off, one pass with 64-bit atomics (default) and two passes with 32-bit ones. Writes $OUT/run15b.txt.
set -u
out=${OUT:-out}
log=$out/run15b.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="visibility buffer|compute rasterizer"
r() { echo "=== $1 ${*:2}" >> "$log"; LUCENT_GLSL_DIR=.gpu/glsl-$1 timeout 60 .gpu/run lucent render $S --width 1920 --height 1080 --frames 12 --set voxel.enabled=false "${@:2}" -o /tmp/x.png 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
r base --set render.rasterizer=hardware
r base
r base --set render.rasterInt64=false
for v in noatomic noclip small16 small256 notiles nosmall nomasked; do r $v; done
r base
