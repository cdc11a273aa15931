// Where a voxel of the full-resolution volumes (albedo, normal, emission, visibility, radiance, bounce light) is
// stored: itself in dense storage, its place in the brick pool with voxel.storage = bricks (shared/voxel.h,
// voxel/bricks.h). Every pass that reads or writes those volumes addresses them through voxelAddress, so both
// storages hold the same values. (The filtered radiance copy of voxel.mipFilter stays dense: its blur reaches into
// bricks no geometry occupies.)
#pragma once
#include "lib/voxel.glsl"

layout(binding = LUCENT_TEX_VOXEL_BRICKS) uniform usampler3D voxelBricks;

// The texel of voxel v in the attribute volumes, or ivec3(-1) (outside the volume or in an empty brick): an invalid
// image access, which loads and atomics return as zero (an empty voxel) and stores and atomics leave alone (OpenGL
// 4.5, 8.26, "Texture Image Loads and Stores").
bool voxelInside(ivec3 v) { return all(greaterThanEqual(v, ivec3(0))) && all(lessThan(v, ivec3(voxelResolution()))); }

ivec3 voxelAddress(ivec3 v) {
  if (voxel.voxelization.z != LUCENT_STORAGE_BRICKS) return v;  // outside the volume: an invalid access too
  if (!voxelInside(v)) return ivec3(-1);
  uint page = texelFetch(voxelBricks, v >> LUCENT_BRICK_SHIFT, 0).r;
  if ((page & LUCENT_BRICK_PRESENT) == 0u) return ivec3(-1);
  ivec3 brick = brickPlace(page);
  return brick * LUCENT_BRICK_SIZE + (v & (LUCENT_BRICK_SIZE - 1));
}

// Whether the radiance volume cone tracing and the mipmaps read is a brick pool (bricks storage without a mip filter).
bool tracedRadianceInBricks() { return voxel.voxelization.w != 0u; }

// The traced radiance volume's texel of voxel v (texelFetch outside a texture is undefined: callers keep v inside).
vec4 fetchTracedRadiance(sampler3D radiance, ivec3 v) {
  if (!tracedRadianceInBricks()) return texelFetch(radiance, v, 0);
  ivec3 at = voxelAddress(v);
  return at.x < 0 ? vec4(0.0) : texelFetch(radiance, at, 0);
}

// The traced radiance volume at uvw, filtered trilinearly and clamped to the edge as its sampler does: the hardware's
// filter on a dense volume; by hand over a brick pool, whose neighbouring bricks need not lie side by side (each of
// the 8 texels found through the page table). Cone samples finer than a voxel read it: specular cones' first ones.
vec4 sampleTracedRadiance(sampler3D radiance, vec3 uvw) {
  if (!tracedRadianceInBricks()) return textureLod(radiance, uvw, 0.0);
  int r = voxelResolution();
  vec3 p = uvw * float(r) - 0.5, f = fract(p);
  ivec3 base = ivec3(floor(p));
  vec4 sum = vec4(0.0);
  for (int i = 0; i < 8; ++i) {
    ivec3 o = ivec3(i & 1, (i >> 1) & 1, i >> 2);
    vec3 w = mix(1.0 - f, f, vec3(o));
    sum += w.x * w.y * w.z * fetchTracedRadiance(radiance, clamp(base + o, ivec3(0), ivec3(r - 1)));
  }
  return sum;
}
