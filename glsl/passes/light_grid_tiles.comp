#version 450 core
// Light grid, tiles (Forward+): a work group per LUCENT_TILE_SIZE^2 tile reads the depth pre-pass's depth (every
// sample with MSAA), and writes the tile's cell: side planes, the view distances of its nearest and farthest
// surface, the box around that slab, and the 2.5D depth mask. A tile with no surface takes no light, unless the
// frame has transparent surfaces (LUCENT_GRID_TRANSPARENT): they are not in the depth buffer and may lie anywhere
// in front of it, so then a tile spans from the near plane to its farthest surface (or the scene's far bound).
#ifndef LUCENT_MSAA_SAMPLES
#define LUCENT_MSAA_SAMPLES 1  // the engine always defines it (and LUCENT_TILE_SIZE); defaults for tools
#endif
#ifndef LUCENT_TILE_SIZE
#define LUCENT_TILE_SIZE 16
#endif
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = LUCENT_TILE_SIZE, local_size_y = LUCENT_TILE_SIZE) in;
#if LUCENT_MSAA_SAMPLES > 1
layout(binding = LUCENT_TEX_SCENE_DEPTH) uniform sampler2DMS sceneDepth;
#else
layout(binding = LUCENT_TEX_SCENE_DEPTH) uniform sampler2D sceneDepth;
#endif

shared uint minDepthBits, maxDepthBits, depthMask;
shared vec2 distances;

float depthSample(ivec2 pixel, int s) {
#if LUCENT_MSAA_SAMPLES > 1
  return texelFetch(sceneDepth, pixel, s).r;
#else
  return texelFetch(sceneDepth, pixel, 0).r;
#endif
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  bool inside = pixel.x < int(frame.viewport.x) && pixel.y < int(frame.viewport.y);
  mat4 inverseProjection = inverse(frame.projection);
  if (gl_LocalInvocationIndex == 0u) {
    minDepthBits = 0xffffffffu;
    maxDepthBits = 0u;
    depthMask = 0u;
  }
  barrier();
  if (inside)
    for (int s = 0; s < LUCENT_MSAA_SAMPLES; ++s) {
      float d = depthSample(pixel, s);
      if (d > 0.0) {  // reversed depth cleared to 0: no surface
        atomicMin(minDepthBits, floatBitsToUint(d));
        atomicMax(maxDepthBits, floatBitsToUint(d));
      }
    }
  barrier();
  bool hasSurface = maxDepthBits != 0u;
  bool transparent = (grid.options.y & LUCENT_GRID_TRANSPARENT) != 0u;
  uint cell = gl_WorkGroupID.x + grid.cells.x * gl_WorkGroupID.y;
  if (gl_LocalInvocationIndex == 0u) {
    float nearPlane = -viewPoint(inverseProjection, vec2(0.0), 1.0).z;
    float nearest = hasSurface ? -viewPoint(inverseProjection, vec2(0.0), uintBitsToFloat(maxDepthBits)).z : 0.0;
    float farthest = hasSurface ? -viewPoint(inverseProjection, vec2(0.0), uintBitsToFloat(minDepthBits)).z : grid.depth.y;
    // Widened by 1e-3: a fragment shaded at its centroid (MSAA), or at a rounding of the same point, lies a little
    // outside the depth range of the samples the pre-pass wrote.
    distances = vec2(transparent ? nearPlane : nearest * (1.0 - 1e-3), farthest * (1.0 + 1e-3));
  }
  barrier();
  if (hasSurface && !transparent && inside)
    for (int s = 0; s < LUCENT_MSAA_SAMPLES; ++s) {
      float d = depthSample(pixel, s);
      if (d > 0.0)
        atomicOr(depthMask, 1u << depthCell(-viewPoint(inverseProjection, vec2(0.0), d).z, distances.x, distances.y));
    }
  barrier();
  if (gl_LocalInvocationIndex != 0u) return;
  vec2 lo, hi;
  cellRectangle(gl_WorkGroupID.x, gl_WorkGroupID.y, lo, hi);
  vec4 planes[4];
  rectanglePlanes(inverseProjection, lo, hi, planes);
  vec3 boxMin = vec3(0.0), boxMax = vec3(0.0);
  bool takesLights = hasSurface || transparent;
  if (takesLights) rectangleBox(inverseProjection, lo, hi, distances.x, distances.y, boxMin, boxMax);
  LightGridCell c;
  c.planes = planes;
  c.boxMin = vec4(boxMin, distances.x);
  c.boxMax = vec4(boxMax, distances.y);
  c.state = uvec4(takesLights ? 1u : 0u, transparent ? 0xffffffffu : depthMask, 0u, 0u);
  cells[cell] = c;
}
