#version 450 core
// Clears the albedo, normal and emission volumes inside [regionMin, regionMax) before voxelization (all of them, or
// the box a dynamic node left and entered). A compute pass: glClearTex(Sub)Image of the r32ui volumes took 2.4 ms
// at 256^3 on an H100 (the voxelizer with every invocation returning at once still cost 2.47 ms at 256^3 and 0.11
// at 64^3), 128 MiB at ~53 GB/s; this writes them at memory speed.
#include "lib/voxel_each.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform writeonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform writeonly uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_EMISSION, r32ui) uniform writeonly uimage3D voxelEmission;
layout(location = LUCENT_LOC_VOXEL_REGION_MIN) uniform ivec3 regionMin;
layout(location = LUCENT_LOC_VOXEL_REGION_MAX) uniform ivec3 regionMax;

void main() {
  // The whole volume in bricks storage: over the brick list (dispatchVoxels); else the region's box.
  bool whole = all(equal(regionMin, ivec3(0))) && all(equal(regionMax, ivec3(voxelResolution())));
  ivec3 p = whole && voxel.voxelization.z == LUCENT_STORAGE_BRICKS ? voxelOfInvocation()
                                                                  : regionMin + ivec3(gl_GlobalInvocationID);
  if (p.x < 0 || any(greaterThanEqual(p, regionMax))) return;
  ivec3 at = voxelAddress(p);  // no brick: nothing stored there
  imageStore(voxelAlbedo, at, uvec4(0u));
  imageStore(voxelNormal, at, uvec4(0u));
  if (voxel.modes.z != 0u) imageStore(voxelEmission, at, uvec4(0u));
}
