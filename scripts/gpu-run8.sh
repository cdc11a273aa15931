#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 8), most needed first (machines are taken back mid-run):
# the compute voxelizer's full dynamic frame with the compute clear of the volumes (64 to 512), the 4K rows run 7's
# many-lights sweep did not reach (bench/lights_sweep_4k_rest.json), what the deferred lighting pass costs with and
# without shadows and GI, then brute force at 262,144 and 1,048,576 lights (one measured frame each: seconds per
# frame) and, on a card other than run 7's H100, the whole sweep again so the table comes from one card.
# Writes $OUT/run8.txt, $OUT/lights-4k/, $OUT/lights-brute/ and $OUT/lights/.
set -u
out=${OUT:-out}
log=$out/run8.txt
S=.scenes/sponza/Sponza.gltf
gpu=$(nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>&1)
echo "$gpu" >> "$log"
r() { echo "=== $*" >> "$log"; timeout 90 "$@" -o /tmp/x.png >> "$log" 2>&1; echo "rc $?" >> "$log"; }
vox="$S --width 1920 --height 1080 --frames 8 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2"
for res in 256 64 128 512; do
  echo "--- full dynamic frame, compute voxelizer, $res^3" >> "$log"
  r .gpu/run lucent render $vox --set voxel.resolution=$res
done
echo "--- 4K rows run 7 missed" >> "$log"
mkdir -p "$out/lights-4k"
timeout 200 .gpu/run lucent bench bench/lights_sweep_4k_rest.json -o "$out/lights-4k" > "$out/lights-4k/bench.log" 2>&1
echo "4k sweep rc $?" >> "$log"
echo "--- what the deferred lighting pass costs (1080p, 256^3, defaults)" >> "$log"
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set shadow.enabled=false
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.enabled=false
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.enabled=false --set shadow.enabled=false
if [[ "$gpu" != *H100* ]]; then
  echo "--- whole sweep on this card" >> "$log"
  mkdir -p "$out/lights"
  timeout 400 .gpu/run lucent bench bench/lights_sweep.json -o "$out/lights" > "$out/lights/bench.log" 2>&1
  echo "sweep rc $?" >> "$log"
fi
echo "--- brute force, 262,144 and 1,048,576 lights" >> "$log"
mkdir -p "$out/lights-brute"
timeout 200 .gpu/run lucent bench bench/lights_brute_large.json -o "$out/lights-brute" > "$out/lights-brute/bench.log" 2>&1
echo "brute rc $?" >> "$log"
