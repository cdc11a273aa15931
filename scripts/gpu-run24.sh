#!/usr/bin/env bash
# Run 24: why forward shading with GI takes 79 ms at 1080p (run 23). Sponza, 1080p, 256^3, static: deferred with
# every pixel traced as the baseline; forward with GI, without diffuse cones, without the specular cone, with 4
# cones; forward without GI. Writes $OUT/run24.txt.
set -u
out=${OUT:-out}
log=$out/run24.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="cone tracing|forward shading|depth pre-pass|sum of"
r() { echo "=== $*" >> "$log"; timeout 90 .gpu/run lucent render "$@" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
base="$S --frames 12 --width 1920 --height 1080 --set voxel.resolution=256"
fw="--set render.shading=forward"
r $base -o /tmp/x.png  # warm-up
r $base --set cone.downsample=1 -o /tmp/x.png
r $base $fw -o /tmp/x.png
r $base $fw --set cone.diffuse=false -o /tmp/x.png
r $base $fw --set cone.specular=false -o /tmp/x.png
r $base $fw --set cone.diffuseCones=4 -o /tmp/x.png
r $base $fw --set voxel.enabled=false -o /tmp/x.png
r $base $fw --width 960 --height 540 -o /tmp/x.png
echo "=== done" >> "$log"
