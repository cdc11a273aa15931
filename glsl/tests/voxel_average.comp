#version 450 core
// Used only by tests/gpu/voxel_test.cpp: `count` invocations average known colours into voxel (0, 0, 0) through the
// same compare-and-swap code the voxelizer uses, all at once, so they contend for one voxel. With group > 1 each
// invocation takes `group` consecutive colours and merges their mean with one weighted compare-and-swap (the compute
// voxelizer's group averages).
#include "lib/voxel_atomics.glsl"

layout(local_size_x = 64) in;
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform coherent volatile uimage3D target;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform coherent volatile uimage3D second;  // pair: colours .zxy
layout(location = LUCENT_LOC_TEST_COUNT) uniform uint count;
layout(location = LUCENT_LOC_TEST_GROUP) uniform uint group;
layout(location = LUCENT_LOC_TEST_PAIR) uniform uint pair;  // 1: both images through the interleaved pair merge (MERGE2)

LUCENT_DEFINE_VOXEL_AVERAGE(averageTarget, mergeTarget, target)
LUCENT_DEFINE_VOXEL_AVERAGE_PAIR(mergeBoth, target, second)

// The i-th test colour; tests/gpu/voxel_test.cpp computes the same values.
vec3 testColor(uint i) { return fract(vec3(0.754877666, 0.569840296, 0.3183098862) * float(i + 1u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  uint n = max(group, 1u), first = i * n, last = min(first + n, count);
  if (first >= count) return;
  vec3 sum = vec3(0.0);
  for (uint j = first; j < last; ++j) sum += clamp(testColor(j), 0.0, 1.0) * 255.0;
  vec3 mean = sum / float(last - first);
  if (pair != 0u)
    mergeBoth(ivec3(0), mean, mean.zxy, last - first);
  else if (group <= 1u)
    averageTarget(ivec3(0), testColor(i));
  else
    mergeTarget(ivec3(0), mean, last - first);
}
