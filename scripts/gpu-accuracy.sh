#!/usr/bin/env bash
# Runs on the GPU machine (see docs/BENCHMARKS.md for the bundle; docs/ACCURACY.md for what it measured): references
# with the bundled `lucent reference` on the machine's CPU cores, then the GI sweep against them. Everything lands
# in one archive, $OUT/accuracy.tgz (the device returns only a few files per call). Plot here afterwards:
#   tar xzf accuracy.tgz -C DIR && /usr/bin/python3 scripts/plot_bench.py DIR/gi/results.csv -o docs/accuracy
# Arguments: reference samples per pixel for the full and the one-bounce reference (default 64 32).
set -u
full=${1:-64} oneBounce=${2:-32}
work=/tmp/accuracy
rm -rf "$work" && mkdir -p "$work" refs
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader > "$work/gpu.txt" 2>&1
for s in cornell_box furnace_box sunlit_courtyard; do
  .gpu/run lucent reference "assets/$s.gltf" -o "refs/$s.exr" --width 960 --height 540 --spp "$full" > "$work/ref_$s.txt" 2>&1
  .gpu/run lucent reference "assets/$s.gltf" -o "refs/${s}_1b.exr" --width 960 --height 540 --spp "$oneBounce" \
    --bounces 1 >> "$work/ref_$s.txt" 2>&1
done
.gpu/run lucent bench bench/gi_sweep.json -o "$work/gi" > "$work/gi.log" 2>&1
tar czf "${OUT:-out}/accuracy.tgz" -C "$work" .
