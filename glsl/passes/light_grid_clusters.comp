#version 450 core
// Light grid, clusters: a thread per cluster (a tile of grid.cells.w pixels times one exponential depth slice)
// writes its cell: the tile's side planes, the slice's view distances (widened by 1e-3 so a pixel on a slice
// boundary, whichever slice rounding puts it in, is inside the cell it is shaded from) and the box around it. With
// LUCENT_GRID_OCCUPANCY only clusters that light_grid_occupancy.comp marked (a visible surface lies in them) take
// lights: the rest cost no assignment and no list entries.
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = LUCENT_GRID_GROUP) in;

void main() {
  uint cell = gl_GlobalInvocationID.x;
  if (cell >= gridCellCount()) return;
  uint x = cell % grid.cells.x, y = (cell / grid.cells.x) % grid.cells.y, k = cell / (grid.cells.x * grid.cells.y);
  mat4 inverseProjection = inverse(frame.projection);
  vec2 lo, hi;
  cellRectangle(x, y, lo, hi);
  vec4 planes[4];
  rectanglePlanes(inverseProjection, lo, hi, planes);
  float nearDistance = (k == 0u ? -viewPoint(inverseProjection, vec2(0.0), 1.0).z : lightGridSliceStart(k, grid.depth));
  float farDistance = lightGridSliceStart(k + 1u, grid.depth);
  nearDistance *= 1.0 - 1e-3;
  farDistance *= 1.0 + 1e-3;
  vec3 boxMin, boxMax;
  rectangleBox(inverseProjection, lo, hi, nearDistance, farDistance, boxMin, boxMax);
  bool occupied = (grid.options.y & LUCENT_GRID_OCCUPANCY) == 0u || cellHeaders[cell].w != 0u;
  LightGridCell c;
  c.planes = planes;
  c.boxMin = vec4(boxMin, nearDistance);
  c.boxMax = vec4(boxMax, farDistance);
  c.state = uvec4(occupied ? 1u : 0u, 0u, 0u, 0u);
  cells[cell] = c;
}
