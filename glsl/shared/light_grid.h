// Light-grid cell addressing, compiled as GLSL and as C++ (tests check lists against a CPU reference with the same
// arithmetic). Clusters slice the view distance exponentially (Olsson, Billeter & Assarsson 2012): slice k covers
// [near (far/near)^(k/S), near (far/near)^((k+1)/S)), so every slice has the same depth-to-width ratio; distances
// below near fall in slice 0 and beyond far in the last. Tiles have one slice.
#pragma once

#include "shared/lang.h"

#ifdef __cplusplus
#include <cmath>
#define LUCENT_GRID_FUNCTION inline
namespace lucent::gpu {
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using uint = std::uint32_t;
using glm::clamp;
using glm::max;
using std::exp;
using std::log;
#else
#define LUCENT_GRID_FUNCTION
#endif

// depth: LightGridUniforms::depth (x near, y far, z slices / ln(far / near)).
LUCENT_GRID_FUNCTION uint lightGridSlice(float viewDistance, vec4 depth, uint slices) {
  if (slices <= 1u) return 0u;
  float s = log(max(viewDistance, depth.x) / depth.x) * depth.z;
  return uint(clamp(s, 0.0f, float(slices - 1u)));
}

// View distance where slice k begins (k = slices gives the far distance).
LUCENT_GRID_FUNCTION float lightGridSliceStart(uint k, vec4 depth) { return depth.x * exp(float(k) / depth.z); }

// The cell of a pixel (integer coordinates, GL's: row 0 at the bottom) at a view distance; cells and depth are
// LightGridUniforms::cells and ::depth. Cells are numbered x fastest, then y, then slice.
LUCENT_GRID_FUNCTION uint lightGridCell(uint pixelX, uint pixelY, float viewDistance, uvec4 cells, vec4 depth) {
  uint x = pixelX / cells.w, y = pixelY / cells.w;
  return x + cells.x * (y + cells.y * lightGridSlice(viewDistance, depth, cells.z));
}

#ifdef __cplusplus
}  // namespace lucent::gpu
#endif
