#version 450 core
// Light grid, clusters: marks the clusters that hold a visible surface (each sample of the depth pre-pass's depth),
// so only those take lights (Olsson et al. 2012, "only occupied clusters"). Marks are plain stores of 1 into the
// header's w: any order of writers gives the same result.
#ifndef LUCENT_MSAA_SAMPLES
#define LUCENT_MSAA_SAMPLES 1  // the engine always defines it (and LUCENT_TILE_SIZE); defaults for tools
#endif
#ifndef LUCENT_TILE_SIZE
#define LUCENT_TILE_SIZE 16
#endif
#include "lib/common.glsl"
#include "lib/light_grid_build.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
#if LUCENT_MSAA_SAMPLES > 1
layout(binding = LUCENT_TEX_SCENE_DEPTH) uniform sampler2DMS sceneDepth;
#else
layout(binding = LUCENT_TEX_SCENE_DEPTH) uniform sampler2D sceneDepth;
#endif

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(frame.viewport.x) || pixel.y >= int(frame.viewport.y)) return;
  mat4 inverseProjection = inverse(frame.projection);
  for (int s = 0; s < LUCENT_MSAA_SAMPLES; ++s) {
#if LUCENT_MSAA_SAMPLES > 1
    float d = texelFetch(sceneDepth, pixel, s).r;
#else
    float d = texelFetch(sceneDepth, pixel, 0).r;
#endif
    if (d <= 0.0) continue;
    float distanceAlong = -viewPoint(inverseProjection, vec2(0.0), d).z;
    cellHeaders[lightGridCell(uint(pixel.x), uint(pixel.y), distanceAlong, grid.cells, grid.depth)].w = 1u;
  }
}
