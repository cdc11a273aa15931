#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine: many-light shading on Sponza with voxel GI off, for 256 .. 1,048,576 random point
# lights of 1 m range, at 1920x1080 and 3840x2160, on every path: brute force, tiled deferred (one pass, with and
# without the 2.5D depth mask), Forward+ (tiles from the light grid), clustered deferred and clustered forward.
# Culling + shading is "deferred lighting" for the deferred paths, "light grid cells" + "light assignment" +
# the share of "forward shading" for the forward ones. Each run is bounded by a timeout (a frame that takes minutes
# is reported as such). Appends to $OUT/lights.txt. Arguments: which parts to run, any of 1080, 2160, knobs
# (default: all three; a GPU call is limited to 10 minutes, so they may go in separate calls).
set -u
out=${OUT:-out}/lights.txt
S=.scenes/sponza/Sponza.gltf
run() {  # run LABEL SECONDS ARGS...
  local label=$1 limit=$2; shift 2
  echo "=== $label: lucent render $*" >> "$out"
  timeout "$limit" .gpu/run lucent render "$@" -o /tmp/x.png 2>&1 |
    grep -E "deferred lighting|forward shading|light grid|light assignment|tiled culling|depth pre-pass|g-buffer|lists|cells|error|warning" >> "$out"
  [[ ${PIPESTATUS[0]} -eq 124 ]] && echo "TIMEOUT after ${limit}s" >> "$out"
}
common="$S --set voxel.enabled=false --set shadow.enabled=false --set lights.randomRange=1.0 --set lights.randomIntensity=2"
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$out" 2>&1
parts=${*:-1080 2160 knobs}
for part in $parts; do
  [[ $part == knobs ]] && continue
  w=$(( part == 1080 ? 1920 : 3840 )) h=$part
  # 1,048,576 lights of 1 m in Sponza put ~800 lights on every pixel (shading, not culling, is then the cost): they
  # also run at 0.25 m (~12 per pixel), with a pool of 2^26 entries (256 MiB).
  for n in 256 1024 4096 65536 1048576 1048576r; do
    frames=8 k=$n extra=""
    [[ $n == 1048576 ]] && frames=3 extra="--set lights.listCapacity=67108864"
    [[ $n == 1048576r ]] && k=1048576 frames=4 extra="--set lights.listCapacity=67108864 --set lights.randomRange=0.25"
    a="$common --width $w --height $h --frames $frames --set lights.randomCount=$k $extra"
    run "tiled deferred $n ${w}x${h}" 40 $a --set lights.depthMask=false
    run "tiled+2.5D deferred $n ${w}x${h}" 40 $a
    run "forward+ $n ${w}x${h}" 40 $a --set render.shading=forward
    run "clustered deferred $n ${w}x${h}" 40 $a --set lights.culling=clustered
    run "clustered forward $n ${w}x${h}" 40 $a --set lights.culling=clustered --set render.shading=forward
  done
  for n in 256 1024 4096; do
    run "brute force $n ${w}x${h}" 40 $common --width $w --height $h --frames 4 --set lights.randomCount=$n --set lights.culling=brute-force
  done
  run "brute force 65536 ${w}x${h}" 60 $common --width $w --height $h --frames 2 --set lights.randomCount=65536 --set lights.culling=brute-force
done
# Knobs at 1080p, 65536 lights: tile sizes, assignment, cluster shape, MSAA.
[[ " $parts " == *" knobs "* ]] || exit 0
n=65536
for tile in 8 32; do
  run "tiled+2.5D deferred $n tile $tile" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=$n --set lights.tileSize=$tile
  run "forward+ $n tile $tile" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=$n --set render.shading=forward --set lights.tileSize=$tile
done
run "tiled deferred $n depth by reduction" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=$n --set lights.depthReduction=true
run "forward+ $n brute-force assignment" 60 $common --width 1920 --height 1080 --frames 4 --set lights.randomCount=$n --set render.shading=forward --set lights.assignment=brute-force
run "clustered deferred $n brute-force assignment" 60 $common --width 1920 --height 1080 --frames 4 --set lights.randomCount=$n --set lights.culling=clustered --set lights.assignment=brute-force
for c in "16 32" "64 16" "64 32"; do
  set -- $c
  run "clustered deferred $n ${1}px x $2 slices" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=$n --set lights.culling=clustered --set lights.clusterTileSize=$1 --set lights.clusterSlices=$2
done
run "clustered deferred $n no occupancy" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=$n --set lights.culling=clustered --set lights.clusterOccupancy=false
for m in 2 4 8; do
  run "forward+ 1024 MSAA $m" 40 $common --width 1920 --height 1080 --frames 8 --set lights.randomCount=1024 --set render.shading=forward --set render.msaa=$m
done
