// Punctual lights with glTF conventions (KHR_lights_punctual): point and spot intensity in candela, directional
// in lux, inverse-square falloff with the spec's recommended smooth window to zero at `range`, and the spec's
// smooth spot cone between the inner and outer angles. One source for the raster passes (GLSL, through
// lib/lights.glsl) and the reference path tracer (C++).
#pragma once

#include "shared/types.h"

LUCENT_BEGIN_SHARED_CODE

struct LightSample {
  vec3 L;           // unit vector from the surface to the light
  vec3 irradiance;  // normal irradiance the light delivers (before the cosine), 0 when out of range/cone
  float distance;   // metres to the light (0 for directional)
};

LUCENT_FUNCTION LightSample sampleLight(GpuLight light, vec3 position) {
  LightSample s;
  int type = int(light.directionType.w);
  if (type == LUCENT_LIGHT_DIRECTIONAL) {
    s.L = -vec3(light.directionType);
    s.irradiance = vec3(light.color);
    s.distance = 0.0f;
    return s;
  }
  vec3 toLight = vec3(light.positionRange) - position;
  // Clamp the distance: a surface at the light's position must not divide by zero (1 mm, far below any scene).
  float distanceSquared = max(dot(toLight, toLight), 1e-6f);
  s.distance = sqrt(distanceSquared);
  s.L = toLight / s.distance;
  float attenuation = 1.0f / distanceSquared;
  float range = light.positionRange.w;
  if (range > 0.0f) {
    float ratio = s.distance / range;
    float window = clamp(1.0f - ratio * ratio * ratio * ratio, 0.0f, 1.0f);
    attenuation *= window * window;
  }
  if (type == LUCENT_LIGHT_SPOT) {
    float cd = dot(vec3(light.directionType), -s.L);
    float cone = clamp(cd * light.spotShadow.x + light.spotShadow.y, 0.0f, 1.0f);
    attenuation *= cone * cone;
  }
  s.irradiance = vec3(light.color) * attenuation;
  return s;
}

LUCENT_END_SHARED
