// The glTF metallic-roughness BRDF lives in shared/brdf.h, compiled by GLSL and by C++ (the reference path tracer).
#pragma once
#include "shared/brdf.h"

layout(binding = LUCENT_TEX_BRDF_ALBEDO) uniform sampler2D brdfAlbedoTable;

// The directional albedo terms at NdotV and roughness in [0, 1], bilinear between the table's texels.
vec3 brdfAlbedoTerms(float NdotV, float roughness) {
  float n = float(LUCENT_BRDF_TABLE_SIZE);
  vec2 uv = (clamp(vec2(NdotV, roughness), 0.0, 1.0) * (n - 1.0) + 0.5) / n;
  return textureLod(brdfAlbedoTable, uv, 0.0).rgb;
}
