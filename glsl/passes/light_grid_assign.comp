#version 450 core
// Light grid, assignment: which lights reach which cells, in two phases over the same test (sphereTouchesCell):
// LUCENT_PHASE_COUNT counts each cell's lights into its header, light_grid_scan.comp turns the counts into list
// offsets, and LUCENT_PHASE_FILL writes the indices. The lists are compact (no per-cell capacity); a list that
// does not fit the pool is not written and its cell is shaded with every light.
// Two ways to enumerate the pairs:
// - LUCENT_ASSIGN_BINNED (for very many lights): a work group per light visits only the cells its sphere's
//   screen-space bounds and depth span cover, its threads striding over them (a counting sort of (cell, light)
//   pairs by cell). A thread per light was tried first: a light around the camera covers every cell, and its one
//   thread's serial loop set the pass's time (31 ms for 65k clusters on an H100, whatever the light count);
// - otherwise brute force: a work group per cell tests every light.
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = LUCENT_GRID_GROUP) in;

#ifndef LUCENT_ASSIGN_BINNED
shared uint groupCount;
#endif

void record(uint cell, uint light) {
#ifdef LUCENT_PHASE_FILL
  uint slot = atomicAdd(cellHeaders[cell].z, 1u);
  uvec4 header = cellHeaders[cell];
  if (header.y <= grid.options.x && header.x <= grid.options.x - header.y && slot < header.y)
    cellLights[header.x + slot] = light;
#else
  atomicAdd(cellHeaders[cell].y, 1u);
#endif
}

#ifdef LUCENT_ASSIGN_BINNED
// The range of tiles (inclusive) a sphere can touch: its view-space box's corners projected, or every tile when
// the box reaches behind the near plane (a perspective projection folds such corners over).
void sphereTiles(vec4 sphere, float nearPlane, out uvec2 lo, out uvec2 hi) {
  lo = uvec2(0u);
  hi = grid.cells.xy - 1u;
  bool perspective = frame.cameraPosition.w == 0.0;
  if (perspective && -sphere.z - sphere.w <= nearPlane) return;
  vec2 pixelMin = vec2(1e30), pixelMax = vec2(-1e30);
  for (int i = 0; i < 8; ++i) {
    vec3 corner = sphere.xyz + sphere.w * vec3((i & 1) != 0 ? 1.0 : -1.0, (i & 2) != 0 ? 1.0 : -1.0,
                                               (i & 4) != 0 ? 1.0 : -1.0);
    vec4 clip = frame.projection * vec4(corner, 1.0);
    vec2 pixel = (clip.xy / clip.w * 0.5 + 0.5) * frame.viewport.xy;
    pixelMin = min(pixelMin, pixel);
    pixelMax = max(pixelMax, pixel);
  }
  if (pixelMax.x < 0.0 || pixelMax.y < 0.0 || pixelMin.x >= frame.viewport.x || pixelMin.y >= frame.viewport.y) {
    lo = uvec2(1u);
    hi = uvec2(0u);  // off screen: an empty range
    return;
  }
  vec2 size = vec2(grid.cells.w);
  lo = uvec2(clamp(floor(pixelMin / size), vec2(0.0), vec2(grid.cells.xy - 1u)));
  hi = uvec2(clamp(floor(pixelMax / size), vec2(0.0), vec2(grid.cells.xy - 1u)));
}

void main() {
  uint light = gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y;
  if (light >= grid.options.z) return;  // the same for the whole group
  vec4 sphere = lightSphere(lights[light]);
  mat4 inverseProjection = inverse(frame.projection);
  float nearPlane = -viewPoint(inverseProjection, vec2(0.0), 1.0).z;
  uvec2 lo = uvec2(0u), hi = grid.cells.xy - 1u;
  uint sliceLo = 0u, sliceHi = grid.cells.z - 1u;
  if (sphere.w >= 0.0) {
    if (-sphere.z + sphere.w < nearPlane && frame.cameraPosition.w == 0.0) return;  // wholly in front of the near plane
    sphereTiles(sphere, nearPlane, lo, hi);
    sliceLo = lightGridSlice(max(-sphere.z - sphere.w, 0.0) * (1.0 - 1e-3), grid.depth, grid.cells.z);
    sliceHi = lightGridSlice((-sphere.z + sphere.w) * (1.0 + 1e-3), grid.depth, grid.cells.z);
  }
  if (hi.x < lo.x || hi.y < lo.y || sliceHi < sliceLo) return;
  uint nx = hi.x - lo.x + 1u, ny = hi.y - lo.y + 1u, nk = sliceHi - sliceLo + 1u;
  for (uint i = gl_LocalInvocationIndex; i < nx * ny * nk; i += uint(LUCENT_GRID_GROUP)) {
    uint x = lo.x + i % nx, y = lo.y + (i / nx) % ny, k = sliceLo + i / (nx * ny);
    uint cell = x + grid.cells.x * (y + grid.cells.y * k);
    if (sphereTouchesCell(sphere, cell)) record(cell, light);
  }
}
#else
void main() {
  uint cell = gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y;
  if (cell >= gridCellCount() || cells[cell].state.x == 0u) return;  // the same for the whole group
#ifndef LUCENT_PHASE_FILL
  if (gl_LocalInvocationIndex == 0u) groupCount = 0u;
  barrier();
#endif
  for (uint light = gl_LocalInvocationIndex; light < grid.options.z; light += uint(LUCENT_GRID_GROUP)) {
    if (!sphereTouchesCell(lightSphere(lights[light]), cell)) continue;
#ifdef LUCENT_PHASE_FILL
    record(cell, light);
#else
    atomicAdd(groupCount, 1u);
#endif
  }
#ifndef LUCENT_PHASE_FILL
  barrier();
  if (gl_LocalInvocationIndex == 0u) cellHeaders[cell].y = groupCount;
#endif
}
#endif
