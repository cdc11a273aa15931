#!/usr/bin/env bash
# Run 25: where thin walls' cone-tracing time goes. Sponza, 1080p, 256^3, static, voxel.thinWalls=true, with shader
# copies in .exp/ (LUCENT_GLSL_DIR): A as committed, B without the crossing tests, C without the moves (no
# keepToWallSide: no split reads, no look-across fetch), D with neither (the flag fetch kept). Each twice (the first
# process of a shader text runs slow, runs 20-23); the defaults as the baseline. Writes $OUT/run25.txt.
set -u
out=${OUT:-out}
log=$out/run25.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="cone tracing|sum of"
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256"
r() { echo "=== $*" >> "$log"; timeout 90 env "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
r LUCENT_GLSL_DIR=glsl .gpu/run lucent render $base -o /tmp/x.png
r LUCENT_GLSL_DIR=glsl .gpu/run lucent render $base -o /tmp/x.png
for v in A B C D; do
  for i in 1 2; do r LUCENT_GLSL_DIR=.exp/glsl_$v .gpu/run lucent render $base --set voxel.thinWalls=true -o /tmp/x.png; done
done
echo "=== done" >> "$log"
