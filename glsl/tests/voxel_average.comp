#version 450 core
// Used only by tests/gpu/voxel_test.cpp: `count` invocations average known colours into voxel (0, 0, 0) through the
// same compare-and-swap code the voxelizer uses, all at once, so they contend for one voxel. With group > 1 each
// invocation takes `group` consecutive colours and merges their mean with one weighted compare-and-swap (the compute
// voxelizer's group averages).
#include "lib/voxel_atomics.glsl"

layout(local_size_x = 64) in;
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform coherent volatile uimage3D target;
layout(location = 0) uniform uint count;
layout(location = 1) uniform uint group;

LUCENT_DEFINE_VOXEL_AVERAGE(averageTarget, mergeTarget, target)

// The i-th test colour; tests/gpu/voxel_test.cpp computes the same values.
vec3 testColor(uint i) { return fract(vec3(0.754877666, 0.569840296, 0.3183098862) * float(i + 1u)); }

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (group <= 1u) {
    if (i < count) averageTarget(ivec3(0), testColor(i));
    return;
  }
  uint first = i * group, last = min(first + group, count);
  if (first >= count) return;
  vec3 sum = vec3(0.0);
  for (uint j = first; j < last; ++j) sum += clamp(testColor(j), 0.0, 1.0) * 255.0;
  mergeTarget(ivec3(0), sum / float(last - first), last - first);
}
