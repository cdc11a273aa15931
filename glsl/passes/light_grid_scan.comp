#version 450 core
// Light grid: every cell's light count becomes its list's offset (an exclusive prefix sum, saturating so huge
// totals cannot wrap), in three dispatches over blocks of 1024 cells:
//   LUCENT_SCAN_PHASE 0: a work group per block scans its counts in shared memory (local offsets) and writes the
//                        block's total;
//   LUCENT_SCAN_PHASE 1: one work group turns the block totals into block offsets (in chunks of 1024);
//   LUCENT_SCAN_PHASE 2: a work group per block adds its block's offset, resets the fill cursors and records the
//                        statistics: cells whose list does not fit the pool, entries wanted, the largest list,
//                        cells that take lights.
// (One work group scanning every cell, the first version, cost 1.15 ms for 65k clusters and 5.7 ms for 261k on an
// H100, whatever the light count.)
#ifndef LUCENT_SCAN_PHASE
#define LUCENT_SCAN_PHASE 0
#endif
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = 1024) in;
shared uint partial[1024];

// Inclusive saturating scan of partial[] across the work group.
void scanShared(uint t) {
  for (uint stride = 1u; stride < 1024u; stride *= 2u) {  // Hillis-Steele
    uint add = t >= stride ? partial[t - stride] : 0u;
    barrier();
    partial[t] = saturatingAdd(partial[t], add);
    barrier();
  }
}

void main() {
  uint t = gl_LocalInvocationIndex;
  uint count = gridCellCount();
  uint blocks = (count + 1023u) / 1024u;
#if LUCENT_SCAN_PHASE == 0
  uint cell = gl_WorkGroupID.x * 1024u + t;
  uint n = cell < count ? cellHeaders[cell].y : 0u;
  partial[t] = n;
  barrier();
  scanShared(t);
  // Exclusive local offset (a saturated inclusive sum stays saturated).
  if (cell < count) cellHeaders[cell].x = partial[t] == 0xffffffffu ? 0xffffffffu : partial[t] - n;
  if (t == 1023u) blockSums[gl_WorkGroupID.x] = partial[1023];
#elif LUCENT_SCAN_PHASE == 1
  uint carry = 0u;
  for (uint base = 0u; base < blocks; base += 1024u) {
    uint b = base + t;
    uint n = b < blocks ? blockSums[b] : 0u;
    partial[t] = n;
    barrier();
    scanShared(t);
    if (b < blocks) blockSums[blocks + b] = partial[t] == 0xffffffffu ? 0xffffffffu : saturatingAdd(carry, partial[t] - n);
    uint chunk = partial[1023];
    barrier();
    carry = saturatingAdd(carry, chunk);
  }
  if (t == 0u) cullStats.counters.y = carry;  // entries wanted
#else
  uint cell = gl_WorkGroupID.x * 1024u + t;
  if (cell >= count) return;
  uvec4 header = cellHeaders[cell];
  uint offset = header.x == 0xffffffffu ? 0xffffffffu : saturatingAdd(blockSums[blocks + gl_WorkGroupID.x], header.x);
  cellHeaders[cell].x = offset;
  cellHeaders[cell].z = 0u;
  uint n = header.y;
  if (n > 0u && !(n <= grid.options.x && offset <= grid.options.x - n)) atomicAdd(cullStats.counters.x, 1u);
  if (n > 0u) atomicMax(cullStats.counters.z, n);
  if (cells[cell].state.x != 0u) atomicAdd(cullStats.counters.w, 1u);
#endif
}
