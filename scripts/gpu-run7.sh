#!/usr/bin/env bash
# Runs on the NVIDIA GPU machine (docs/BENCHMARKS.md, run 7), shortest first (machines are taken back mid-run):
# binned assignment's lights.groupCellLimit at 1,048,576 lights, where the compute voxelizer's time goes (shader
# variants from scripts/voxelize_variants.py in .exp/, each without one part of the work, and the previous
# commit's binary), then the full many-lights table (bench/lights_sweep.json; its results are rewritten after every
# point).
# Writes $OUT/run7.txt and $OUT/lights/.
set -u
# Packed to fit the 64 MiB the device takes: the variants and the previous commit's binary.
[[ -f .exp/exp.tgz ]] && tar xzf .exp/exp.tgz -C .exp
[[ -f .gpu/bin/lucent-old.gz ]] && gunzip -f .gpu/bin/lucent-old.gz && chmod +x .gpu/bin/lucent-old
out=${OUT:-out}
log=$out/run7.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
git log -1 --format=%h >> "$log" 2>/dev/null
r() { echo "=== $*" >> "$log"; timeout 60 "$@" -o /tmp/x.png 2>&1 | grep -E "deferred lighting|forward shading|light grid|light assignment|voxelize|inject|mipmaps|cone|sum of medians|pre-pass|g-buffer|tone map|error|warning|voxel stats" >> "$log"; }
common="$S --set voxel.enabled=false --set shadow.enabled=false --set lights.randomIntensity=2 --width 1920 --height 1080 --frames 4 --set lights.randomCount=1048576 --set lights.listCapacity=67108864"
for limit in 256 64 16 0; do
  echo "--- groupCellLimit $limit range 0.25" >> "$log"
  r .gpu/run lucent render $common --set lights.randomRange=0.25 --set lights.groupCellLimit=$limit --set render.shading=forward --set lights.culling=tiled
  r .gpu/run lucent render $common --set lights.randomRange=0.25 --set lights.groupCellLimit=$limit --set render.shading=deferred --set lights.culling=clustered
done
vox="$S --width 1920 --height 1080 --frames 8 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2"
for res in 256 64; do
  echo "--- voxelize $res: this commit, then the previous one (a barrier between draws)" >> "$log"
  r .gpu/run lucent render $vox --set voxel.resolution=$res
  r .gpu/run lucent-old render $vox --set voxel.resolution=$res
done
for v in nocas notex onewrite setup empty; do
  echo "--- voxelize variant $v 256" >> "$log"
  LUCENT_GLSL_DIR=.exp/$v r .gpu/run lucent render $vox --set voxel.resolution=256
done
for v in nocas empty; do
  echo "--- voxelize variant $v 64" >> "$log"
  LUCENT_GLSL_DIR=.exp/$v r .gpu/run lucent render $vox --set voxel.resolution=64
done
echo "--- lights sweep" >> "$log"
mkdir -p "$out/lights"
timeout 330 .gpu/run lucent bench bench/lights_sweep.json -o "$out/lights" > "$out/lights/bench.log" 2>&1
echo "sweep rc $?" >> "$log"
for limit in 256 16; do
  echo "--- groupCellLimit $limit range 1.0" >> "$log"
  r .gpu/run lucent render $common --set lights.randomRange=1.0 --set lights.groupCellLimit=$limit --set render.shading=forward --set lights.culling=tiled
  r .gpu/run lucent render $common --set lights.randomRange=1.0 --set lights.groupCellLimit=$limit --set render.shading=deferred --set lights.culling=clustered
done
echo "--- what the deferred lighting pass costs (1080p, 256^3, defaults)" >> "$log"
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.resolution=256 --set shadow.enabled=false
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.enabled=false
r .gpu/run lucent render $S --width 1920 --height 1080 --frames 8 --set voxel.enabled=false --set shadow.enabled=false
