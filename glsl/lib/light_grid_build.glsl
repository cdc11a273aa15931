// What the passes that build the light grid share: its buffers (writable) and the test of a light's sphere
// against one cell. A cell is a screen tile (Forward+: bounded in depth by its surfaces, optionally with a 2.5D
// depth mask) or a cluster (a tile times an exponential depth slice).
#pragma once
#include "lib/light_culling.glsl"
#include "shared/light_grid.h"

layout(std140, binding = LUCENT_UBO_LIGHT_GRID) uniform LightGridBlock { LightGridUniforms grid; };
layout(std430, binding = LUCENT_SSBO_GRID_CELLS) buffer GridCellBlock { LightGridCell cells[]; };
layout(std430, binding = LUCENT_SSBO_GRID_HEADERS) buffer GridHeaderBlock { uvec4 cellHeaders[]; };
layout(std430, binding = LUCENT_SSBO_GRID_LIST) buffer GridListBlock { uint cellLights[]; };
layout(std430, binding = LUCENT_SSBO_LIGHT_CULL_STATS) buffer LightCullStatsBlock { LightCullStats cullStats; };
layout(std430, binding = LUCENT_SSBO_GRID_BLOCKS) buffer GridBlockBlock { uint blockSums[]; };  // prefix-sum blocks
// Binned assignment's large lights (light_grid_assign.comp): the indirect dispatch of the pass that visits their
// cells (xyz: work groups, w: how many), and their indices.
layout(std430, binding = LUCENT_SSBO_GRID_LARGE_LIGHTS) buffer GridLargeLightBlock {
  uvec4 largeDispatch;
  uint largeLights[];
};

uint gridCellCount() { return grid.cells.x * grid.cells.y * grid.cells.z; }

bool sphereTouchesCell(vec4 sphere, uint cell) {
  if (cells[cell].state.x == 0u) return false;  // a sky tile, or a cluster with no surface in it: 4 bytes read
  LightGridCell c = cells[cell];
  if (sphere.w < 0.0) return true;    // unbounded light
  float distanceAlong = -sphere.z;
  if (distanceAlong + sphere.w < c.boxMin.w || distanceAlong - sphere.w > c.boxMax.w) return false;
  if (!sphereInsidePlanes(sphere, c.planes)) return false;
  if ((grid.options.y & LUCENT_GRID_DEPTH_MASK) != 0u &&
      (sphereDepthMask(sphere, c.boxMin.w, c.boxMax.w) & c.state.y) == 0u)
    return false;
  if ((grid.options.y & LUCENT_GRID_BOX_TEST) != 0u) return sphereTouchesBox(sphere, c.boxMin.xyz, c.boxMax.xyz);
  return true;
}

// The cell's screen rectangle in NDC (tiles at the right and top edges reach past the viewport: conservative).
void cellRectangle(uint x, uint y, out vec2 lo, out vec2 hi) {
  lo = vec2(uvec2(x, y) * grid.cells.w) * frame.viewport.zw * 2.0 - 1.0;
  hi = vec2(uvec2(x + 1u, y + 1u) * grid.cells.w) * frame.viewport.zw * 2.0 - 1.0;
}

uint saturatingAdd(uint a, uint b) {
  uint s = a + b;
  return s < a ? 0xffffffffu : s;
}
