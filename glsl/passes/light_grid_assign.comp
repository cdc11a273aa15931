#version 450 core
// Light grid, assignment: which lights reach which cells, in two phases over the same test (sphereTouchesCell):
// LUCENT_PHASE_COUNT counts each cell's lights into its header, light_grid_scan.comp turns the counts into list
// offsets, and LUCENT_PHASE_FILL writes the indices. The lists are compact (no per-cell capacity); a list that
// does not fit the pool is not written and its cell is shaded with every light.
// Two ways to enumerate the pairs:
// - LUCENT_ASSIGN_BINNED (for very many lights): a counting sort of (cell, light) pairs by cell, over each light's
//   candidate cells (its sphere's screen-space tiles times its depth slices). Each thread of a work group bounds
//   one light; the group lays the candidates of its lights that have at most grid.assign.x of them end to end
//   with a prefix sum in shared memory, and its threads stride over that concatenation, each finding its light by
//   binary search, so the work is balanced whatever the lights' sizes and each light is bounded once. Lights with
//   more candidates are appended to a list in the count phase; LUCENT_ASSIGN_LARGE visits each with a work group of
//   its own (an indirect dispatch). The split also bounds every thread's loop (at most grid.assign.x
//   iterations, or cells / LUCENT_GRID_LARGE_GROUP), which llvmpipe needs: it ends any loop nest after 65,535
//   iterations, silently. Two earlier designs, measured on the GPU: a thread per light (a light around the camera
//   covers every cell, and its one thread's serial loop set the pass's time: 31 ms for 65k clusters on an H100),
//   and a work group per light (every thread bounding the same light, 2^20 groups in each phase: 3.8 ms for 2^20
//   small lights at 1080p on an H200);
// - otherwise brute force: a work group per cell tests every light.
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

#ifdef LUCENT_ASSIGN_LARGE
#define LUCENT_ASSIGN_BINNED
layout(local_size_x = LUCENT_GRID_LARGE_GROUP) in;
#else
layout(local_size_x = LUCENT_GRID_GROUP) in;
#endif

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

#ifndef LUCENT_ASSIGN_LARGE
#if LUCENT_GRID_GROUP != 64
#error "lib/group_runs.glsl shares work among 64 invocations"
#endif
#include "lib/group_runs.glsl"
// The group's lights: view-space spheres and candidate cells (x and y tile origin, first slice, nx | ny << 16),
// their counts laid end to end by lib/group_runs.glsl.
shared vec4 groupSpheres[LUCENT_GRID_GROUP];
shared uvec4 groupRanges[LUCENT_GRID_GROUP];
#endif

// How many cells light `light` may touch, and which (a box of tiles times a run of slices); 0 when it touches none.
uint candidateCells(uint light, out vec4 sphere, out uvec4 range) {
  sphere = vec4(0.0);
  range = uvec4(0u);
  if (light >= grid.options.z) return 0u;
  sphere = lightSphere(lights[light]);
  uvec2 lo = uvec2(0u), hi = grid.cells.xy - 1u;
  uint sliceLo = 0u, sliceHi = grid.cells.z - 1u;
  if (sphere.w >= 0.0) {
    float nearPlane = grid.depth.w;
    if (-sphere.z + sphere.w < nearPlane && frame.cameraPosition.w == 0.0) return 0u;  // wholly before the near plane
    sphereTiles(sphere, nearPlane, lo, hi);
    sliceLo = lightGridSlice(max(-sphere.z - sphere.w, 0.0) * (1.0 - 1e-3), grid.depth, grid.cells.z);
    sliceHi = lightGridSlice((-sphere.z + sphere.w) * (1.0 + 1e-3), grid.depth, grid.cells.z);
  }
  if (hi.x < lo.x || hi.y < lo.y || sliceHi < sliceLo) return 0u;
  uint nx = hi.x - lo.x + 1u, ny = hi.y - lo.y + 1u;
  range = uvec4(lo, sliceLo, nx | (ny << 16));  // a grid is at most 65535 cells wide and high
  return nx * ny * (sliceHi - sliceLo + 1u);    // at most the cell count
}

#ifdef LUCENT_ASSIGN_LARGE
void main() {
  uint index = gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y;
  if (index >= largeDispatch.w) return;  // the same for the whole group
  uint light = largeLights[index];
  vec4 sphere;
  uvec4 r;
  uint count = candidateCells(light, sphere, r);  // every thread bounds the light: no barrier, few such lights
  uint nx = r.w & 0xffffu, ny = r.w >> 16;
  for (uint i = gl_LocalInvocationIndex; i < count; i += uint(LUCENT_GRID_LARGE_GROUP)) {
    uint cell = r.x + i % nx + grid.cells.x * (r.y + (i / nx) % ny + grid.cells.y * (r.z + i / (nx * ny)));
    if (sphereTouchesCell(sphere, cell)) record(cell, light);
  }
}
#else
void main() {
  uint t = gl_LocalInvocationIndex;
  uint firstLight = (gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y) * uint(LUCENT_GRID_GROUP);
  vec4 sphere;
  uvec4 range;
  uint count = candidateCells(firstLight + t, sphere, range);
  if (count > min(grid.assign.x, 1024u)) {
#ifndef LUCENT_PHASE_FILL
    // The large-light pass's groups: x up to 65535, y rows of them (the pass skips indices past the count).
    uint index = atomicAdd(largeDispatch.w, 1u);
    largeLights[index] = firstLight + t;
    atomicMax(largeDispatch.x, min(index + 1u, 65535u));
    atomicMax(largeDispatch.y, index / 65535u + 1u);
#endif
    count = 0u;
  }
  groupSpheres[t] = sphere;
  groupRanges[t] = range;
  groupEnds[t] = count;
  LUCENT_GROUP_RUNS_SCAN(t)
  uint total = groupEnds[LUCENT_GRID_GROUP - 1];  // at most 64 x 1024
  for (uint i = t; i < total; i += uint(LUCENT_GRID_GROUP)) {
    uint j = groupRunHolding(i);
    uint local = i - groupRunStart(j);
    uvec4 r = groupRanges[j];
    uint nx = r.w & 0xffffu, ny = r.w >> 16;
    uint cell = r.x + local % nx + grid.cells.x * (r.y + (local / nx) % ny + grid.cells.y * (r.z + local / (nx * ny)));
    if (sphereTouchesCell(groupSpheres[j], cell)) record(cell, firstLight + j);
  }
}
#endif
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
