// The environment map (Scene::environment) as the passes read it: the radiance arriving from a direction, filtered
// over a cone's footprint. Bound on LUCENT_TEX_ENVIRONMENT by GpuScene::bindEnvironment.
#pragma once

#include "shared/bindings.h"
#include "shared/environment.h"

layout(binding = LUCENT_TEX_ENVIRONMENT) uniform sampler2D environmentMap;

// Radiance from unit direction d averaged over a cone of half-angle tangent `tanHalfAngle` (0: one texel): the mip
// level whose texels span the cone's angular diameter at the equator, where a texel spans 2 pi / width radians.
vec3 environmentRadiance(vec3 d, float tanHalfAngle) {
  float texelAngle = 2.0 * PI / float(textureSize(environmentMap, 0).x);
  float level = log2(max(2.0 * atan(tanHalfAngle) / texelAngle, 1.0));
  return textureLod(environmentMap, environmentUv(d), level).rgb;
}
