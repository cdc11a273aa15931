set -u
S=.scenes/sponza/Sponza.gltf
LUCENT_GLSL_DIR=.exp/glsl_fb .gpu/run lucent render $S --width 960 --height 540 --set voxel.resolution=256 --set render.shading=forward --set tonemap.operator=none -o $OUT/fb.exr 2>&1 | tail -2
