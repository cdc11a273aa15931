#version 450 core
// Anisotropic mipmaps, first level: each texel of the six half-resolution directional volumes integrates its 2x2x2
// children of the (isotropic) full-resolution radiance volume along its direction. One dispatch writes all six.
// LUCENT_MIP_EMISSION: the children are the voxels' emission alone (opaque where occupied), for the fixed-bounce
// mode's first gather, which gives emitted light its bounce off the first surface (passes/voxel_bounce.h).
#include "lib/voxel_bricks.glsl"
#include "lib/voxel_mip.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

#ifdef LUCENT_MIP_EMISSION
layout(binding = LUCENT_TEX_VOXEL_EMISSION_SOURCE) uniform usampler3D emissionSource;
layout(binding = LUCENT_TEX_VOXEL_ALBEDO_SOURCE) uniform usampler3D albedoSource;
vec4 child(ivec3 v) {
  ivec3 at = voxelAddress(v);
  if (at.x < 0) return vec4(0.0);  // texelFetch outside a texture is undefined
  bool occupied = voxelOccupied(texelFetch(albedoSource, at, 0).r);
  return occupied ? vec4(voxelColor(texelFetch(emissionSource, at, 0).r) * voxel.emission.x, 1.0) : vec4(0.0);
}
#else
layout(binding = LUCENT_TEX_VOXEL_SOURCE) uniform sampler3D source;
vec4 child(ivec3 v) { return fetchTracedRadiance(source, v); }
#endif
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 0, rgba16f) uniform writeonly image3D outPX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 1, rgba16f) uniform writeonly image3D outNX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 2, rgba16f) uniform writeonly image3D outPY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 3, rgba16f) uniform writeonly image3D outNY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 4, rgba16f) uniform writeonly image3D outPZ;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 5, rgba16f) uniform writeonly image3D outNZ;

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(p, imageSize(outPX)))) return;
  vec4 children[8];
  for (int i = 0; i < 8; ++i) children[i] = child(2 * p + ivec3(i & 1, (i >> 1) & 1, i >> 2));
  imageStore(outPX, p, integrateChildren(children, 0));
  imageStore(outNX, p, integrateChildren(children, 1));
  imageStore(outPY, p, integrateChildren(children, 2));
  imageStore(outNY, p, integrateChildren(children, 3));
  imageStore(outPZ, p, integrateChildren(children, 4));
  imageStore(outNZ, p, integrateChildren(children, 5));
}
