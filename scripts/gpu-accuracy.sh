#!/usr/bin/env bash
# Runs on the GPU machine (see docs/BENCHMARKS.md for the bundle; docs/ACCURACY.md for what it measured): references
# with the bundled `lucent reference` on the machine's CPU cores, then the GI sweep against them. Everything lands
# in one archive, $OUT/accuracy.tgz (the device returns only a few files per call). Plot here afterwards:
#   tar xzf accuracy.tgz -C DIR && /usr/bin/python3 scripts/plot_bench.py DIR/gi/results.csv -o docs/accuracy
# Arguments: reference samples per pixel for the full and the one-bounce reference (default 64 32), and for Crytek
# Sponza's (default 1024 512; its arcades are lit indirectly and need many more; 0 skips Sponza: it needs
# .scenes/sponza, see docs/BENCHMARKS.md).
set -u
full=${1:-64} oneBounce=${2:-32} sponzaFull=${3:-1024} sponzaOneBounce=${4:-512}
work=/tmp/accuracy
rm -rf "$work" && mkdir -p "$work" refs
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader > "$work/gpu.txt" 2>&1
for s in cornell_box furnace_box sunlit_courtyard; do
  .gpu/run lucent reference "assets/$s.gltf" -o "refs/$s.exr" --width 960 --height 540 --spp "$full" > "$work/ref_$s.txt" 2>&1
  .gpu/run lucent reference "assets/$s.gltf" -o "refs/${s}_1b.exr" --width 960 --height 540 --spp "$oneBounce" \
    --bounces 1 >> "$work/ref_$s.txt" 2>&1
done
.gpu/run lucent bench bench/gi_sweep.json -o "$work/gi" > "$work/gi.log" 2>&1
tar czf "${OUT:-out}/accuracy.tgz" -C "$work" .  # again below: what is done comes back if the call runs out of time
if [[ $sponzaFull -gt 0 ]]; then
  S=.scenes/sponza/Sponza.gltf
  .gpu/run lucent reference $S -o refs/sponza.exr --width 960 --height 540 --spp "$sponzaFull" > "$work/ref_sponza.txt" 2>&1
  .gpu/run lucent reference $S -o refs/sponza_1b.exr --width 960 --height 540 --spp "$sponzaOneBounce" --bounces 1 \
    >> "$work/ref_sponza.txt" 2>&1
  .gpu/run lucent bench bench/sponza_gi.json -o "$work/sponza" > "$work/sponza.log" 2>&1
  cp refs/sponza.exr refs/sponza_1b.exr "$work/"
fi
tar czf "${OUT:-out}/accuracy.tgz" -C "$work" .
