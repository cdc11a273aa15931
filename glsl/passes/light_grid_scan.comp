#version 450 core
// Light grid: one work group turns every cell's light count into its list's offset (an exclusive prefix sum,
// 1024 cells per step, saturating so huge totals cannot wrap), resets the fill cursors, and records the
// statistics: cells whose list does not fit the pool, entries wanted, the largest list, cells that take lights.
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = 1024) in;
shared uint partial[1024];
shared uint carry;

void main() {
  uint t = gl_LocalInvocationIndex;
  if (t == 0u) carry = 0u;
  barrier();
  uint count = gridCellCount(), overflowed = 0u, largest = 0u, takers = 0u;
  for (uint base = 0u; base < count; base += 1024u) {
    uint cell = base + t;
    uint n = cell < count ? cellHeaders[cell].y : 0u;
    partial[t] = n;
    barrier();
    for (uint stride = 1u; stride < 1024u; stride *= 2u) {  // Hillis-Steele inclusive scan
      uint add = t >= stride ? partial[t - stride] : 0u;
      barrier();
      partial[t] = saturatingAdd(partial[t], add);
      barrier();
    }
    if (cell < count) {
      uint offset = saturatingAdd(carry, partial[t] - n);  // partial[t] >= n unless it saturated
      if (partial[t] == 0xffffffffu) offset = 0xffffffffu;
      cellHeaders[cell].x = offset;
      cellHeaders[cell].z = 0u;
      if (n > 0u && !(n <= grid.options.x && offset <= grid.options.x - n)) ++overflowed;
      largest = max(largest, n);
      if (cells[cell].state.x != 0u) ++takers;
    }
    barrier();
    if (t == 1023u) carry = saturatingAdd(carry, partial[1023]);
    barrier();
  }
  atomicAdd(cullStats.counters.x, overflowed);
  atomicMax(cullStats.counters.z, largest);
  atomicAdd(cullStats.counters.w, takers);
  if (t == 0u) cullStats.counters.y = carry;
}
