// The glTF 2.0 metallic-roughness BRDF (glTF spec, Appendix B): Lambert diffuse weighted by (1 - F), GGX normal
// distribution, height-correlated Smith visibility (Heitz 2014), Schlick Fresnel. alpha = roughness^2.
// One source for the raster passes (GLSL, through lib/brdf.glsl) and the reference path tracer (C++,
// engine/reference), so both render the same material model.
#pragma once

#include "shared/lang.h"

LUCENT_BEGIN_SHARED_CODE

// Clamp roughness away from 0: a perfect mirror under a punctual light is a delta (all or nothing per pixel).
LUCENT_FUNCTION float alphaFromRoughness(float roughness) { return max(roughness * roughness, 2e-3f); }

// Normal-incidence reflectance: 4% for dielectrics, the base colour for metals.
LUCENT_FUNCTION vec3 specularF0(vec3 baseColor, float metallic) { return mix(vec3(0.04f), baseColor, metallic); }

LUCENT_FUNCTION float distributionGgx(float NdotH, float alpha) {
  float a2 = alpha * alpha;
  float d = NdotH * NdotH * (a2 - 1.0f) + 1.0f;
  return a2 / (PI * d * d);
}

// V = G / (4 NdotL NdotV), height-correlated Smith for GGX.
LUCENT_FUNCTION float visibilitySmithGgxCorrelated(float NdotL, float NdotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0f - a2) + a2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0f - a2) + a2);
  float sum = ggxV + ggxL;
  return sum > 0.0f ? 0.5f / sum : 0.0f;
}

LUCENT_FUNCTION vec3 fresnelSchlick(vec3 f0, float VdotH) {
  float m = clamp(1.0f - VdotH, 0.0f, 1.0f);
  float m5 = (m * m) * (m * m) * m;
  return f0 + (1.0f - f0) * m5;
}

// BRDF times cos(theta_l): what multiplies the irradiance-normal light (E) to give outgoing radiance.
LUCENT_FUNCTION vec3 evaluateBrdfCosine(vec3 N, vec3 V, vec3 L, vec3 baseColor, float metallic, float roughness) {
  float NdotL = dot(N, L);
  if (NdotL <= 0.0f) return vec3(0.0f);
  float NdotV = max(dot(N, V), 1e-4f);  // grazing views: keep the visibility term finite
  vec3 H = normalize(L + V);
  float NdotH = max(dot(N, H), 0.0f);
  float VdotH = max(dot(V, H), 0.0f);
  float alpha = alphaFromRoughness(roughness);
  vec3 f0 = specularF0(baseColor, metallic);
  vec3 F = fresnelSchlick(f0, VdotH);
  vec3 diffuse = (1.0f - F) * (1.0f - metallic) * baseColor / PI;
  vec3 specular = F * distributionGgx(NdotH, alpha) * visibilitySmithGgxCorrelated(NdotL, NdotV, alpha);
  return (diffuse + specular) * NdotL;
}

// The BRDF's directional albedo: what it reflects toward V of light arriving evenly over the hemisphere, per lobe,
// as three terms of NdotV and roughness (engine/render/brdf_albedo.cpp integrates them from the functions above;
// lib/brdf.glsl reads them from a table of LUCENT_BRDF_TABLE_SIZE^2 texels, NdotV = i / (N - 1) along x, roughness
// = j / (N - 1) along y). With Fc = (1 - V.H)^5, so that Schlick's F = f0 (1 - Fc) + Fc:
// x = integral of D Vis (1 - Fc) cos, y = integral of D Vis Fc cos (the specular lobe reflects f0 x + y),
// z = integral of (1 - Fc) cos / pi (the diffuse lobe reflects (1 - f0) z (1 - metallic) baseColor).
// Cone-traced light is one radiance per cone, so these, not F at N.V, are what the lobes make of it.
#define LUCENT_BRDF_TABLE_SIZE 32

LUCENT_FUNCTION vec3 specularAlbedo(vec3 f0, vec3 terms) { return f0 * terms.x + vec3(terms.y); }

LUCENT_FUNCTION vec3 diffuseAlbedo(vec3 baseColor, float metallic, vec3 f0, vec3 terms) {
  return (vec3(1.0f) - f0) * (terms.z * (1.0f - metallic)) * baseColor;
}

LUCENT_END_SHARED
