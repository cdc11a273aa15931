#!/usr/bin/env bash
# Run 16: the compute rasterizer after run 15b's findings (storage-buffer atomics, 64-bit where present, clipping in
# its own dispatch, tiles listed by a work group per triangle) against the hardware rasterizer: the visibility pass
# alone (Sponza 1080p, GI off) for LUCENT_RASTER_SMALL 8..128 (shader variants under .gpu/glsl-*), 64- and 32-bit,
# then the full dynamic frame (1080p, 256^3) both ways, and the images compared. Writes $OUT/run16.txt.
set -u
out=${OUT:-out}
log=$out/run16.txt
S=.scenes/sponza/Sponza.gltf
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader >> "$log" 2>&1
keep="voxelize|inject|mipmaps|visibility|material bins|resolve|cone|lighting|tone map|sum of|compute rasterizer"
r() { echo "=== $1 ${*:2}" >> "$log"; LUCENT_GLSL_DIR=.gpu/glsl-$1 timeout 60 .gpu/run lucent render $S --frames 12 "${@:2}" 2>&1 | grep -E "$keep" | grep -v MiB >> "$log"; }
d="--width 1920 --height 1080 --set voxel.enabled=false"
r base $d --set render.rasterizer=hardware -o $out/direct_hw.exr
r base $d -o $out/direct_cs.exr
r base $d --set render.rasterInt64=false -o $out/direct_cs32.exr
for n in 8 16 32 128; do r small$n $d -o /tmp/x.png; done
r base $d -o /tmp/x.png
vox="--width 1920 --height 1080 --set voxel.revoxelizeEveryFrame=true --set voxel.voxelizer=compute --set cone.downsample=2 --set voxel.resolution=256"
r base $vox --set render.rasterizer=hardware -o $out/frame_hw.png
r base $vox -o $out/frame_cs.png
r base $vox --set render.rasterizer=hardware -o /tmp/x.png
r base $vox -o /tmp/x.png
for f in direct_cs direct_cs32; do echo "=== compare $f.exr direct_hw.exr" >> "$log"; .gpu/run lucent compare $out/$f.exr $out/direct_hw.exr >> "$log" 2>&1; done
echo "=== compare frame_cs.png frame_hw.png" >> "$log"; .gpu/run lucent compare $out/frame_cs.png $out/frame_hw.png >> "$log" 2>&1
rm -f $out/*.exr
