// Shadow-map lookups shared by deferred lighting and voxel radiance injection. Depth is reversed (1 near, 0 far):
// a receiver is lit where it is at least as near the light as the stored occluder (GL_GEQUAL comparison).
#pragma once

layout(binding = LUCENT_TEX_SHADOW_MAPS) uniform sampler2DArrayShadow shadowMaps;

// The layer of `light` that sees `position`: its only layer, or for point lights the cube face of the major axis.
int shadowLayer(GpuLight light, vec3 position) {
  int first = int(light.spotShadow.z);
  if (int(light.directionType.w) != LUCENT_LIGHT_POINT) return first;
  vec3 d = position - light.positionRange.xyz;
  vec3 a = abs(d);
  if (a.x >= a.y && a.x >= a.z) return first + (d.x >= 0.0 ? 0 : 1);
  if (a.y >= a.z) return first + (d.y >= 0.0 ? 2 : 3);
  return first + (d.z >= 0.0 ? 4 : 5);
}

// Fraction of `light` reaching `position` (1 = lit). The receiver moves `normalOffsetTexels` shadow texels along N
// (their world size grows with distance for perspective views); `pcfRadius` texels of comparison taps (0 = one tap,
// still bilinearly filtered by the comparison sampler).
float shadowFactor(GpuLight light, vec3 position, vec3 N, float lightDistance, float normalOffsetTexels,
                   float pcfRadius, float inverseResolution) {
  if (light.spotShadow.z < 0.0) return 1.0;
  int layer = shadowLayer(light, position);
  GpuShadowView view = shadowViews[layer];
  float texelWorld = view.params.x * (view.params.y > 0.0 ? lightDistance : 1.0);
  vec4 clip = view.viewProjection * vec4(position + N * normalOffsetTexels * texelWorld, 1.0);
  if (clip.w <= 0.0) return 1.0;
  vec3 p = clip.xyz / clip.w;
  vec2 uv = p.xy * 0.5 + 0.5;
  if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || p.z <= 0.0) return 1.0;
  // textureGrad with zero gradients (the maps have one level): no implicit derivatives, which in a fragment shader
  // would keep a divergent per-light loop in lockstep with its helper invocations.
  if (pcfRadius <= 0.0) return textureGrad(shadowMaps, vec4(uv, float(layer), p.z), vec2(0.0), vec2(0.0));
  // Taps up to 1.5 texels apart: each comparison tap is bilinear (it weighs a 2x2 texel footprint), so the grid of
  // taps leaves no texel out, and a radius of 1.5 texels takes 3 x 3 taps instead of 5 x 5 (on an H100
  // the 25 taps cost 0.37 ms of the lighting pass at 1080p).
  int taps = int(ceil(pcfRadius / 1.5));
  float step = pcfRadius / float(taps) * inverseResolution;
  float sum = 0.0;
  for (int y = -taps; y <= taps; ++y)
    for (int x = -taps; x <= taps; ++x)
      sum += textureGrad(shadowMaps, vec4(uv + vec2(x, y) * step, float(layer), p.z), vec2(0.0), vec2(0.0));
  return sum / float((2 * taps + 1) * (2 * taps + 1));
}
