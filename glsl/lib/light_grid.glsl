// Reading the light grid while shading (forward and clustered deferred): a pixel's cell and the sum over its list.
// Needs lib/shading.glsl before it.
#pragma once
#include "shared/light_grid.h"

layout(std140, binding = LUCENT_UBO_LIGHT_GRID) uniform LightGridBlock { LightGridUniforms grid; };
layout(std430, binding = LUCENT_SSBO_GRID_HEADERS) readonly buffer GridHeaderBlock { uvec4 cellHeaders[]; };
layout(std430, binding = LUCENT_SSBO_GRID_LIST) readonly buffer GridListBlock { uint cellLights[]; };

// Whether a cell's list fit the pool (written without overflowing uint: offsets saturate, see light_grid_scan.comp).
bool gridListFits(uvec4 header) { return header.y <= grid.options.x && header.x <= grid.options.x - header.y; }

uint gridCellOf(ivec2 pixel, float viewDistance) {
  return lightGridCell(uint(pixel.x), uint(pixel.y), viewDistance, grid.cells, grid.depth);
}

// Radiance from the lights of `cell`'s list; a list that did not fit the pool is replaced by every light (slow,
// counted in the stats, never wrong). `listed` gets the number of lights the list holds.
vec3 shadeGridCell(uint cell, vec3 position, vec3 N, vec3 V, vec3 baseColor, float metallic, float roughness,
                   inout float shadowSum, out uint listed) {
  uvec4 header = cellHeaders[cell];
  vec3 radiance = vec3(0.0);
  listed = header.y;
  if (!gridListFits(header)) {
    for (uint i = 0u; i < frame.counts.x; ++i)
      radiance += shadeLight(i, position, N, V, baseColor, metallic, roughness, shadowSum);
  } else {
    for (uint k = 0u; k < header.y; ++k)
      radiance += shadeLight(cellLights[header.x + k], position, N, V, baseColor, metallic, roughness, shadowSum);
  }
  return radiance;
}
