// Sharing out uneven work within a work group of 64 (binned light assignment, the compute voxelizer): each
// invocation t owns an item with count_t pieces of work; the group lays the items' runs end to end and its
// invocations stride over the concatenation, so the work is balanced whatever the counts. Usage, from main() in
// uniform control flow:
//   groupEnds[t] = count;  LUCENT_GROUP_RUNS_SCAN(t);  uint total = groupEnds[63];
//   for (uint i = t; i < total; i += 64u) { uint j = groupRunHolding(i); uint local = i - groupRunStart(j); ... }
#pragma once

shared uint groupEnds[64];  // after the scan: inclusive prefix sum of the counts

// Inclusive prefix sum of groupEnds in place (Hillis-Steele); a macro because it holds barriers. The total must stay
// below 2^32 (callers bound each count).
#define LUCENT_GROUP_RUNS_SCAN(t)                                   \
  barrier();                                                        \
  for (uint offset_ = 1u; offset_ < 64u; offset_ *= 2u) {           \
    uint before_ = (t) >= offset_ ? groupEnds[(t) - offset_] : 0u;  \
    barrier();                                                      \
    groupEnds[(t)] += before_;                                      \
    barrier();                                                      \
  }

// The item whose run holds piece i (< the total): how many runs end at or before it. A binary search written out,
// so it adds no loop iterations (llvmpipe ends an invocation's loops after 65,535 iterations in all).
uint groupRunHolding(uint i) {
  uint j = groupEnds[31] <= i ? 32u : 0u;
  j += groupEnds[j + 15u] <= i ? 16u : 0u;
  j += groupEnds[j + 7u] <= i ? 8u : 0u;
  j += groupEnds[j + 3u] <= i ? 4u : 0u;
  j += groupEnds[j + 1u] <= i ? 2u : 0u;
  j += groupEnds[j] <= i ? 1u : 0u;
  return j;
}

// The first piece of item j's run.
uint groupRunStart(uint j) { return j > 0u ? groupEnds[j - 1u] : 0u; }
