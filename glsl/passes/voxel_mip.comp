#version 450 core
// Anisotropic mipmaps, further levels: level L of each directional volume from its own level L-1, integrating the
// 2x2x2 children along that volume's direction. One dispatch per level writes all six volumes.
#include "lib/voxel.glsl"
#include "lib/voxel_mip.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL) uniform sampler3D directional[6];
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 0, rgba16f) uniform writeonly image3D outPX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 1, rgba16f) uniform writeonly image3D outNX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 2, rgba16f) uniform writeonly image3D outPY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 3, rgba16f) uniform writeonly image3D outNY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 4, rgba16f) uniform writeonly image3D outPZ;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 5, rgba16f) uniform writeonly image3D outNZ;
layout(location = LUCENT_LOC_SOURCE_LEVEL) uniform int sourceLevel;

#ifdef LUCENT_MIP_FROM_POOL
// voxel.storage = bricks, the first level of the mipmapped textures: the children are level 0's texels in the brick
// pools bound as `directional` (zero in an empty brick).
layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS) uniform usampler3D directionalBricks;
vec4 fetchChild(int direction, ivec3 t) {
  uint page = texelFetch(directionalBricks, t / LUCENT_DIRECTIONAL_BRICK, 0).r;
  if ((page & LUCENT_BRICK_PRESENT) == 0u) return vec4(0.0);
  ivec3 place = brickPlace(page);
  return texelFetch(directional[direction], place * LUCENT_DIRECTIONAL_CELL + 1 + t % LUCENT_DIRECTIONAL_BRICK, 0);
}
#else
vec4 fetchChild(int direction, ivec3 t) { return texelFetch(directional[direction], t, sourceLevel); }
#endif

vec4 integrate(int direction, ivec3 p) {
  vec4 children[8];
  for (int i = 0; i < 8; ++i) children[i] = fetchChild(direction, 2 * p + ivec3(i & 1, (i >> 1) & 1, i >> 2));
  return integrateChildren(children, direction);
}

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(p, imageSize(outPX)))) return;
  imageStore(outPX, p, integrate(0, p));
  imageStore(outNX, p, integrate(1, p));
  imageStore(outPY, p, integrate(2, p));
  imageStore(outNY, p, integrate(3, p));
  imageStore(outPZ, p, integrate(4, p));
  imageStore(outNZ, p, integrate(5, p));
}
