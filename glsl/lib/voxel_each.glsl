// Compute passes over every voxel of the volume (injection, the bounce gathers, clearing): which voxel an invocation
// handles. Dense storage: its global id, in groups over the whole volume. voxel.storage = bricks: a voxel of the pool
// place its work group belongs to (LUCENT_BRICK_GROUPS groups per place, in a 2D grid of groups: dispatchVoxels,
// voxel/voxel_volume.h), found in the brick list, so only the occupied bricks' voxels are visited.
#pragma once
#include "lib/voxel_bricks.glsl"

layout(std430, binding = LUCENT_SSBO_VOXEL_BRICK_LIST) readonly buffer VoxelBrickList { uint voxelBrickList[]; };

// The voxel, or ivec3(-1) for none.
ivec3 voxelOfInvocation() {
  if (voxel.voxelization.z != LUCENT_STORAGE_BRICKS) {
    ivec3 v = ivec3(gl_GlobalInvocationID);
    return voxelInside(v) ? v : ivec3(-1);
  }
  uint group = gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
  uint place = group / uint(LUCENT_BRICK_GROUPS), part = group % uint(LUCENT_BRICK_GROUPS);
  if (place >= uint(voxelBrickList.length())) return ivec3(-1);
  uint entry = voxelBrickList[place];
  if (entry == LUCENT_BRICK_UNUSED) return ivec3(-1);
  const uint side = uint(LUCENT_BRICK_SIZE / LUCENT_VOXEL_GROUP);  // groups along a brick's side
  ivec3 offset = ivec3(part % side, (part / side) % side, part / (side * side)) * LUCENT_VOXEL_GROUP;
  return brickPlace(entry) * LUCENT_BRICK_SIZE + offset + ivec3(gl_LocalInvocationID);
}
