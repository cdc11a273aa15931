// Punctual lights with glTF conventions (KHR_lights_punctual): point and spot intensity in candela, directional
// in lux, inverse-square falloff with the spec's recommended smooth window to zero at `range`, and the spec's
// smooth spot cone between the inner and outer angles.
#pragma once

struct LightSample {
  vec3 L;          // unit vector from the surface to the light
  vec3 irradiance; // normal irradiance the light delivers (before the cosine), 0 when out of range/cone
  float distance;  // metres to the light (0 for directional)
};

LightSample sampleLight(GpuLight light, vec3 position) {
  LightSample s;
  int type = int(light.directionType.w);
  if (type == LUCENT_LIGHT_DIRECTIONAL) {
    s.L = -light.directionType.xyz;
    s.irradiance = light.color.rgb;
    s.distance = 0.0;
    return s;
  }
  vec3 toLight = light.positionRange.xyz - position;
  // Clamp the distance: a surface at the light's position must not divide by zero (1 mm, far below any scene).
  float distanceSquared = max(dot(toLight, toLight), 1e-6);
  s.distance = sqrt(distanceSquared);
  s.L = toLight / s.distance;
  float attenuation = 1.0 / distanceSquared;
  float range = light.positionRange.w;
  if (range > 0.0) {
    float ratio = s.distance / range;
    float window = clamp(1.0 - ratio * ratio * ratio * ratio, 0.0, 1.0);
    attenuation *= window * window;
  }
  if (type == LUCENT_LIGHT_SPOT) {
    float cd = dot(light.directionType.xyz, -s.L);
    float cone = clamp(cd * light.spotShadow.x + light.spotShadow.y, 0.0, 1.0);
    attenuation *= cone * cone;
  }
  s.irradiance = light.color.rgb * attenuation;
  return s;
}
