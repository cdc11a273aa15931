// Order-independent-enough averaging of RGBA8 values in r32ui volumes with imageAtomicCompSwap (Crassin & Green,
// "Octree-Based Sparse Voxelization Using the GPU Hardware Rasterizer", OpenGL Insights ch. 22): each writer reads
// the stored (average, count), folds its value in as a running mean, and retries until its compare-and-swap wins.
// Differences from the chapter, and why:
// - the retry loop is bounded (LUCENT_VOXEL_MAX_CAS_ITERATIONS) so contention can never hang the GPU; a writer that
//   runs out of retries is dropped and counted in VoxelStats (a later writer still lands);
// - the count saturates at 255 (8 bits) instead of wrapping to 0: beyond 255 writers each new value moves the
//   average by 1/255 of its difference, an exponential moving average over roughly the last 255 values, and the
//   stored value stays within [min, max] of the values written (tests/gpu/voxel_test.cpp states the bound);
// - images are declared globally and the function is stamped out per image by a macro: GLSL cannot pass images by
//   reference, and the seed design deadlocked when it tried to average into several textures at once.
#pragma once
#include "lib/voxel_bricks.glsl"

layout(std430, binding = LUCENT_SSBO_VOXEL_STATS) buffer VoxelStatsBlock { VoxelStats voxelStats; };

// The stored (average, count) `previous` with n values of mean mean255 (in [0, 255]) folded in, as n single writes
// would fold them (the weight of the stored average is its count; a saturated count weighs as 255, so one write
// moves the average by 1/255 of its difference).
uint foldVoxelValue(uint previous, vec3 mean255, uint n) {
  vec4 current = unpackVoxelValue(previous);
  float count = current.a + float(n), weight = float(n) / min(count, max(255.0, float(n)));
  return packVoxelValue(current.rgb + (mean255 - current.rgb) * weight, uint(min(count, 255.0)));
}

// NAME(coord, value) folds one value in [0, 1] into IMAGE's voxel; MERGE(coord, mean255, n) folds n values of mean
// mean255 at once: the compute voxelizer's work groups sum their writes to one voxel in shared memory first
// (passes/voxelize_compute.comp) and merge each sum with one such loop. The first swap assumes an empty voxel; its
// result is the stored value. Coordinates are voxels, addressed through voxelAddress (lib/voxel_bricks.glsl); a voxel
// of the volume in no brick is counted (VoxelStats) and not written. (Starting from an imageLoad of the coherent
// image instead measured 5.8x slower on an H100: docs/HISTORY.md.)
#define LUCENT_DEFINE_VOXEL_AVERAGE(NAME, MERGE, IMAGE)                                   \
  void MERGE(ivec3 voxelCoord, vec3 mean255, uint n) {                                   \
    ivec3 coord = voxelAddress(voxelCoord);                                              \
    if (coord.x < 0) {                                                                   \
      if (voxelInside(voxelCoord)) atomicAdd(voxelStats.counters.y, 1u);                 \
      return;                                                                            \
    }                                                                                    \
    uint expected = 0u;                                                                  \
    uint desired = packVoxelValue(mean255, n);                                           \
    for (int i = 0; i < LUCENT_VOXEL_MAX_CAS_ITERATIONS; ++i) {                          \
      uint previous = imageAtomicCompSwap(IMAGE, coord, expected, desired);              \
      if (previous == expected) return;                                                  \
      expected = previous;                                                               \
      desired = foldVoxelValue(previous, mean255, n);                                    \
    }                                                                                    \
    atomicAdd(voxelStats.counters.x, 1u);                                                \
  }                                                                                      \
  void NAME(ivec3 coord, vec3 value) { MERGE(coord, clamp(value, 0.0, 1.0) * 255.0, 1u); }

// MERGE2(coord, meanA, meanB, n): MERGE into two images at once (a voxel's albedo and normal). Each attribute keeps
// its own average and its own compare-and-swap; the two loops run interleaved, so both swaps of a round are in
// flight together and their round trips overlap instead of adding up (a swap's result is needed before the next).
#define LUCENT_DEFINE_VOXEL_AVERAGE_PAIR(MERGE2, IMAGE_A, IMAGE_B)                              \
  void MERGE2(ivec3 voxelCoord, vec3 meanA, vec3 meanB, uint n) {                             \
    ivec3 coord = voxelAddress(voxelCoord);                                                    \
    if (coord.x < 0) {                                                                         \
      if (voxelInside(voxelCoord)) atomicAdd(voxelStats.counters.y, 2u);                       \
      return;                                                                                  \
    }                                                                                          \
    uint expectedA = 0u, expectedB = 0u;                                                       \
    uint desiredA = packVoxelValue(meanA, n), desiredB = packVoxelValue(meanB, n);             \
    bool pendingA = true, pendingB = true;                                                     \
    for (int i = 0; i < LUCENT_VOXEL_MAX_CAS_ITERATIONS && (pendingA || pendingB); ++i) {      \
      uint previousA = expectedA, previousB = expectedB;                                       \
      if (pendingA) previousA = imageAtomicCompSwap(IMAGE_A, coord, expectedA, desiredA);      \
      if (pendingB) previousB = imageAtomicCompSwap(IMAGE_B, coord, expectedB, desiredB);      \
      pendingA = previousA != expectedA;                                                       \
      pendingB = previousB != expectedB;                                                       \
      if (pendingA) expectedA = previousA, desiredA = foldVoxelValue(previousA, meanA, n);     \
      if (pendingB) expectedB = previousB, desiredB = foldVoxelValue(previousB, meanB, n);     \
    }                                                                                          \
    if (pendingA || pendingB) atomicAdd(voxelStats.counters.x, (pendingA ? 1u : 0u) + (pendingB ? 1u : 0u)); \
  }
