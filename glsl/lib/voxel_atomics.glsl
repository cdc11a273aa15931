// Order-independent-enough averaging of RGBA8 values in r32ui volumes with imageAtomicCompSwap (Crassin & Green,
// "Octree-Based Sparse Voxelization Using the GPU Hardware Rasterizer", OpenGL Insights ch. 22): each writer reads
// the stored (average, count), folds its value in as a running mean, and retries until its compare-and-swap wins.
// Differences from the chapter, and why:
// - the retry loop is bounded (LUCENT_VOXEL_MAX_CAS_ITERATIONS) so contention can never hang the GPU; a writer that
//   runs out of retries is dropped and counted in VoxelStats (a later writer still lands);
// - the count saturates at 255 (8 bits) instead of wrapping to 0: beyond 255 writers each new value moves the
//   average by 1/255 of its difference, an exponential moving average over roughly the last 255 values, and the
//   stored value stays within [min, max] of the values written (tests/gpu/voxel_atomics_test.cpp states the bound);
// - images are declared globally and the function is stamped out per image by a macro: GLSL cannot pass images by
//   reference, and the seed design deadlocked when it tried to average into several textures at once.
#pragma once
#include "lib/voxel.glsl"

layout(std430, binding = LUCENT_SSBO_VOXEL_STATS) buffer VoxelStatsBlock { VoxelStats voxelStats; };

#define LUCENT_DEFINE_VOXEL_AVERAGE(NAME, IMAGE)                                             \
  void NAME(ivec3 coord, vec3 value) {                                                       \
    vec3 value255 = clamp(value, 0.0, 1.0) * 255.0;                                          \
    /* The first swap assumes an empty voxel; its result is the stored value. (Starting from an imageLoad of     \
       the coherent image instead measured 5.8x slower on an H100: docs/BENCHMARKS.md, run 2.) */              \
    uint expected = 0u;                                                                      \
    uint desired = packVoxelValue(value255, 1u);                                             \
    for (int i = 0; i < LUCENT_VOXEL_MAX_CAS_ITERATIONS; ++i) {                              \
      uint previous = imageAtomicCompSwap(IMAGE, coord, expected, desired);                  \
      if (previous == expected) return;                                                      \
      expected = previous;                                                                   \
      vec4 current = unpackVoxelValue(previous);                                             \
      float count = min(current.a + 1.0, 255.0);                                             \
      desired = packVoxelValue(current.rgb + (value255 - current.rgb) / count, uint(count)); \
    }                                                                                        \
    atomicAdd(voxelStats.counters.x, 1u);                                                    \
  }
