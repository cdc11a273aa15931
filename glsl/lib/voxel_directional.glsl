// The six directional volumes of the anisotropic mipmaps (+X -X +Y -Y +Z -Z: the direction a cone travels), sampled
// at a fractional mip level. Dense storage: one mipmapped texture each, filtered by the hardware. voxel.storage =
// bricks: level 0 lives in six brick pools (cells of LUCENT_DIRECTIONAL_CELL^3 texels with an apron, found through
// their page table) and levels 1.. in six mipmapped textures; a sample below level 1 blends the two by hand.
#pragma once
#include "lib/voxel.glsl"

layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL) uniform sampler3D voxelDirectional[6];
layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL_POOL) uniform sampler3D voxelDirectionalPool[6];
layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS) uniform usampler3D voxelDirectionalBricks;

#ifdef LUCENT_DIRECTIONAL_BRICKS
bool directionalInBricks() { return true; }
#else
bool directionalInBricks() { return false; }
#endif

// Where level 0's trilinear footprint at uvw lies in the pools (normalized pool coordinates, w 1), or w 0 when every
// texel it reaches lies in an empty brick (all zero). Any brick whose cell holds the whole footprint gives the dense
// texture's answer: per axis the bricks of the footprint's two texels both do, so the first present one of those
// (up to 8 at a brick's corner, one almost everywhere) is taken. uvw is clamped to the volume, as the dense
// sampler's clamp to edge does (the apron repeats the edge texels).
vec4 directionalPoolCoordinate(vec3 uvw) {
  int n = max(voxelResolution() / 2, 1);
  vec3 q = clamp(uvw, 0.0, 1.0) * float(n);
  ivec3 t0 = ivec3(floor(q - 0.5));
  ivec3 lo = clamp(t0, ivec3(0), ivec3(n - 1)) / LUCENT_DIRECTIONAL_BRICK;
  ivec3 hi = clamp(t0 + 1, ivec3(0), ivec3(n - 1)) / LUCENT_DIRECTIONAL_BRICK;
  for (int i = 0; i < 8; ++i) {
    ivec3 pick = ivec3(i & 1, (i >> 1) & 1, i >> 2);
    if (any(greaterThan(pick, ivec3(notEqual(lo, hi))))) continue;  // the same brick again
    ivec3 b = mix(lo, hi, bvec3(pick));
    uint page = texelFetch(voxelDirectionalBricks, b, 0).r;
    if ((page & LUCENT_BRICK_PRESENT) == 0u) continue;
    ivec3 place = brickPlace(page);
    vec3 cell = vec3(place * LUCENT_DIRECTIONAL_CELL) + 1.0 + (q - vec3(b * LUCENT_DIRECTIONAL_BRICK));
    return vec4(cell / vec3(textureSize(voxelDirectionalPool[0], 0)), 1.0);
  }
  return vec4(0.0);
}

// One directional volume by index (a sampler array takes only dynamically uniform indices), dense or level 1.. of
// the bricks storage at `lod`.
vec4 sampleDirectionalTexture(int index, vec3 uvw, float lod) {
  if (index == 0) return textureLod(voxelDirectional[0], uvw, lod);
  if (index == 1) return textureLod(voxelDirectional[1], uvw, lod);
  if (index == 2) return textureLod(voxelDirectional[2], uvw, lod);
  if (index == 3) return textureLod(voxelDirectional[3], uvw, lod);
  if (index == 4) return textureLod(voxelDirectional[4], uvw, lod);
  return textureLod(voxelDirectional[5], uvw, lod);
}
vec4 samplePool(int index, vec4 at) {
  if (at.w == 0.0) return vec4(0.0);
  if (index == 0) return textureLod(voxelDirectionalPool[0], at.xyz, 0.0);
  if (index == 1) return textureLod(voxelDirectionalPool[1], at.xyz, 0.0);
  if (index == 2) return textureLod(voxelDirectionalPool[2], at.xyz, 0.0);
  if (index == 3) return textureLod(voxelDirectionalPool[3], at.xyz, 0.0);
  if (index == 4) return textureLod(voxelDirectionalPool[4], at.xyz, 0.0);
  return textureLod(voxelDirectionalPool[5], at.xyz, 0.0);
}

// Directional volume `index` at mip `level` (>= 0). Each texture is read at one place in the code: a copy of the
// sampling per call site costs llvmpipe's compiler and the GPU's instruction cache.
vec4 sampleDirectionalVolume(int index, vec3 uvw, float level) {
  bool pools = directionalInBricks() && level < 1.0;
  vec4 fine = pools ? samplePool(index, directionalPoolCoordinate(uvw)) : vec4(0.0);
  if (pools && level <= 0.0) return fine;
  vec4 coarse = sampleDirectionalTexture(index, uvw, directionalInBricks() ? max(level - 1.0, 0.0) : level);
  return pools ? mix(fine, coarse, level) : coarse;
}

// The three volumes a cone travelling along `direction` faces, blended by its squared components: of the dense
// textures (or levels 1.. of bricks storage) at `lod`, and of the pools at `at`.
vec4 sampleFacing(vec3 uvw, vec3 direction, float lod) {
  vec3 w = direction * direction;
  vec4 x = direction.x >= 0.0 ? textureLod(voxelDirectional[0], uvw, lod) : textureLod(voxelDirectional[1], uvw, lod);
  vec4 y = direction.y >= 0.0 ? textureLod(voxelDirectional[2], uvw, lod) : textureLod(voxelDirectional[3], uvw, lod);
  vec4 z = direction.z >= 0.0 ? textureLod(voxelDirectional[4], uvw, lod) : textureLod(voxelDirectional[5], uvw, lod);
  return w.x * x + w.y * y + w.z * z;
}
vec4 samplePoolsFacing(vec4 at, vec3 direction) {
  if (at.w == 0.0) return vec4(0.0);
  vec3 w = direction * direction, p = at.xyz;
  vec4 x = direction.x >= 0.0 ? textureLod(voxelDirectionalPool[0], p, 0.0) : textureLod(voxelDirectionalPool[1], p, 0.0);
  vec4 y = direction.y >= 0.0 ? textureLod(voxelDirectionalPool[2], p, 0.0) : textureLod(voxelDirectionalPool[3], p, 0.0);
  vec4 z = direction.z >= 0.0 ? textureLod(voxelDirectionalPool[4], p, 0.0) : textureLod(voxelDirectionalPool[5], p, 0.0);
  return w.x * x + w.y * y + w.z * z;
}

vec4 sampleDirectional(vec3 uvw, vec3 direction, float level) {
  bool pools = directionalInBricks() && level < 1.0;
  vec4 fine = pools ? samplePoolsFacing(directionalPoolCoordinate(uvw), direction) : vec4(0.0);  // one lookup for all
  if (pools && level <= 0.0) return fine;
  vec4 coarse = sampleFacing(uvw, direction, directionalInBricks() ? max(level - 1.0, 0.0) : level);
  return pools ? mix(fine, coarse, level) : coarse;
}
