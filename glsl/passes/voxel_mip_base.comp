#version 450 core
// Anisotropic mipmaps, first level: each texel of the six half-resolution directional volumes integrates its 2x2x2
// children of the (isotropic) full-resolution radiance volume along its direction, each child as seen from that
// direction (facing, below). One dispatch writes all six:
// the whole volumes, or with voxel.storage = bricks the cells of level 0's brick pools (lib/voxel_directional.glsl).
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
layout(binding = LUCENT_TEX_VOXEL_NORMAL_SOURCE) uniform usampler3D normalSource;

// The stored normal of voxel v; zero where it is empty (no write counted), as in an empty brick, so that the blur of
// voxel.mipFilter, which reaches into empty voxels, is seen from every side in both storages.
vec3 childNormal(ivec3 v) {
  ivec3 at = voxelAddress(v);
  uint bits = at.x < 0 ? 0u : texelFetch(normalSource, at, 0).r;
  return voxelOccupied(bits) ? voxelColor(bits) * 2.0 - 1.0 : vec3(0.0);
}

// How much of a voxel a cone travelling along `d` sees. A surface reflects and emits from the side its normal faces
// and, in the reference, a cone leaving it never meets it again; from behind a voxel is therefore neither lit nor
// opaque: the cones that leave a surface do not see its own voxels (which occluded them, the open plane's AO, and lit
// them with their own light, a quarter of what a voxel gathered in the furnace) and a wall's lit outer face is not
// seen from inside. Full from edge-on, none from 30 degrees behind. n: the voxel's stored normal; shorter than 0.25
// where opposite faces share the voxel, which is seen both ways (as inject_shade.comp lights it from both sides).
float facing(vec3 n, vec3 d) {
  float len = length(n);
  if (len < 0.25) return 1.0;
  return clamp(1.0 + 2.0 * dot(n / len, -d), 0.0, 1.0);
}

layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 0, rgba16f) uniform writeonly image3D outPX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 1, rgba16f) uniform writeonly image3D outNX;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 2, rgba16f) uniform writeonly image3D outPY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 3, rgba16f) uniform writeonly image3D outNY;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 4, rgba16f) uniform writeonly image3D outPZ;
layout(binding = LUCENT_IMG_VOXEL_MIP_OUT + 5, rgba16f) uniform writeonly image3D outNZ;

layout(std430, binding = LUCENT_SSBO_DIRECTIONAL_BRICK_LIST) readonly buffer DirectionalBrickList {
  uint directionalBrickList[];
};

void main() {
  ivec3 g = ivec3(gl_GlobalInvocationID), p = g, at = g;
#ifdef LUCENT_DIRECTIONAL_BRICKS
  {
    // Over the cells of level 0's pools, LUCENT_CELL_GROUPS work groups each (a 2D grid of groups): each texel of
    // the cell, apron included (the texel beside the brick, or the volume's edge texel again), from the brick the
    // brick list says the cell holds.
    uint group = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
    uint cell = group / uint(LUCENT_CELL_GROUPS), part = group % uint(LUCENT_CELL_GROUPS);
    if (cell >= uint(directionalBrickList.length()) || directionalBrickList[cell] == LUCENT_BRICK_UNUSED) return;
    const uint side = uint(LUCENT_CELL_GROUP_SIDE);
    ivec3 j = ivec3(part % side, (part / side) % side, part / (side * side)) * LUCENT_VOXEL_GROUP +
              ivec3(gl_LocalInvocationID);
    if (any(greaterThanEqual(j, ivec3(LUCENT_DIRECTIONAL_CELL)))) return;
    ivec3 b = brickPlace(directionalBrickList[cell]);
    uvec3 pool = uvec3(imageSize(outPX)) / uint(LUCENT_DIRECTIONAL_CELL);
    ivec3 place = ivec3(cell % pool.x, (cell / pool.x) % pool.y, cell / (pool.x * pool.y));
    p = clamp(b * LUCENT_DIRECTIONAL_BRICK + j - 1, ivec3(0), ivec3(max(voxelResolution() / 2, 1) - 1));
    at = place * LUCENT_DIRECTIONAL_CELL + j;
  }
#else
  if (any(greaterThanEqual(p, imageSize(outPX)))) return;
#endif
  vec4 children[8];
  vec3 normals[8];
  for (int i = 0; i < 8; ++i) {
    ivec3 v = 2 * p + ivec3(i & 1, (i >> 1) & 1, i >> 2);
    children[i] = child(v);
    normals[i] = childNormal(v);
  }
  vec4 out6[6];
  for (int d = 0; d < 6; ++d) {
    vec4 seen[8];
    for (int i = 0; i < 8; ++i) seen[i] = children[i] * facing(normals[i], directionVector(d));
    out6[d] = integrateChildren(seen, d);
  }
  imageStore(outPX, at, out6[0]);
  imageStore(outNX, at, out6[1]);
  imageStore(outPY, at, out6[2]);
  imageStore(outNY, at, out6[3]);
  imageStore(outPZ, at, out6[4]);
  imageStore(outNZ, at, out6[5]);
}
