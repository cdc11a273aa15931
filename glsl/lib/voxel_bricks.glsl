// Where a voxel of the attribute volumes (albedo, normal, emission, visibility) is stored: itself in dense storage,
// its place in the brick pool with voxel.storage = bricks (shared/voxel.h, voxel/bricks.h). Every pass that reads or
// writes those volumes addresses them through voxelAddress, so both storages hold the same values.
#pragma once
#include "lib/voxel.glsl"

layout(binding = LUCENT_TEX_VOXEL_BRICKS) uniform usampler3D voxelBricks;

// The texel of voxel v in the attribute volumes, or ivec3(-1) (outside the volume or in an empty brick): an invalid
// image access, which loads and atomics return as zero (an empty voxel) and stores and atomics leave alone (OpenGL
// 4.5, 8.26, "Texture Image Loads and Stores").
bool voxelInside(ivec3 v) { return all(greaterThanEqual(v, ivec3(0))) && all(lessThan(v, ivec3(voxelResolution()))); }

ivec3 voxelAddress(ivec3 v) {
  if (!voxelInside(v)) return ivec3(-1);
  if (voxel.voxelization.z != LUCENT_STORAGE_BRICKS) return v;
  uint page = texelFetch(voxelBricks, v >> LUCENT_BRICK_SHIFT, 0).r;
  if ((page & LUCENT_BRICK_PRESENT) == 0u) return ivec3(-1);
  uint mask = (1u << LUCENT_BRICK_COORD_BITS) - 1u;
  ivec3 brick = ivec3(page & mask, (page >> LUCENT_BRICK_COORD_BITS) & mask, (page >> (2 * LUCENT_BRICK_COORD_BITS)) & mask);
  return brick * LUCENT_BRICK_SIZE + (v & (LUCENT_BRICK_SIZE - 1));
}
