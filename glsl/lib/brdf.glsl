// The glTF 2.0 metallic-roughness BRDF (glTF spec, Appendix B): Lambert diffuse weighted by (1 - F), GGX normal
// distribution, height-correlated Smith visibility (Heitz 2014), Schlick Fresnel. alpha = roughness^2.
#pragma once

float distributionGgx(float NdotH, float alpha) {
  float a2 = alpha * alpha;
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}

// V = G / (4 NdotL NdotV), height-correlated Smith for GGX.
float visibilitySmithGgxCorrelated(float NdotL, float NdotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float ggxL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  float sum = ggxV + ggxL;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

vec3 fresnelSchlick(vec3 f0, float VdotH) {
  float m = clamp(1.0 - VdotH, 0.0, 1.0);
  float m5 = (m * m) * (m * m) * m;
  return f0 + (1.0 - f0) * m5;
}

// BRDF times cos(theta_l): what multiplies the irradiance-normal light (E) to give outgoing radiance.
vec3 evaluateBrdfCosine(vec3 N, vec3 V, vec3 L, vec3 baseColor, float metallic, float roughness) {
  float NdotL = dot(N, L);
  if (NdotL <= 0.0) return vec3(0.0);
  float NdotV = max(dot(N, V), 1e-4);  // grazing views: keep the visibility term finite
  vec3 H = normalize(L + V);
  float NdotH = max(dot(N, H), 0.0);
  float VdotH = max(dot(V, H), 0.0);
  // Clamp roughness away from 0: a perfect mirror under a punctual light is a delta (all or nothing per pixel).
  float alpha = max(roughness * roughness, 2e-3);
  vec3 f0 = mix(vec3(0.04), baseColor, metallic);
  vec3 F = fresnelSchlick(f0, VdotH);
  vec3 diffuse = (1.0 - F) * (1.0 - metallic) * baseColor / PI;
  vec3 specular = F * distributionGgx(NdotH, alpha) * visibilitySmithGgxCorrelated(NdotL, NdotV, alpha);
  return (diffuse + specular) * NdotL;
}
