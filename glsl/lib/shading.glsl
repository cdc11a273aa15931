// Shading shared by the deferred lighting pass and forward shading: one punctual light through the glTF BRDF with
// its shadow, the composition of cone-traced indirect light, the light-count heat map and the debug views.
// Needs lib/brdf.glsl, lib/lights.glsl and lib/shadows.glsl before it.
#pragma once

// Outgoing radiance at the surface from light i (shadowed where it owns shadow maps); shadowSum gets its shadow term.
vec3 shadeLight(uint i, vec3 position, vec3 N, vec3 V, vec3 baseColor, float metallic, float roughness,
                inout float shadowSum) {
  GpuLight light = lights[i];
  LightSample s = sampleLight(light, position);
  if (dot(N, s.L) <= 0.0 || max(s.irradiance.r, max(s.irradiance.g, s.irradiance.b)) <= 0.0) return vec3(0.0);
  float visible = shadowFactor(light, position, N, s.distance, frame.shadow.y, frame.shadow.x, frame.shadow.z);
  shadowSum += visible;
  return evaluateBrdfCosine(N, V, s.L, baseColor, metallic, roughness) * s.irradiance * visible;
}

// Cone-traced indirect light: diffuse irradiance / pi (indirectD.rgb, AO in .a) and specular radiance, each times
// its lobe's directional albedo (shared/brdf.h: Schlick's F at N.V instead counts the grazing Fresnel peak of a
// mirror for rough surfaces too, and takes it from the diffuse lobe); the material's occlusion and (optionally) cone
// AO scale both.
vec3 composeIndirect(vec4 indirectD, vec3 indirectS, vec3 N, vec3 V, vec3 baseColor, float metallic, float roughness,
                     float occlusion) {
  vec3 f0 = specularF0(baseColor, metallic);
  vec3 terms = brdfAlbedoTerms(max(dot(N, V), 0.0), roughness);
  float visibility = occlusion * (1.0 - frame.indirect.y * indirectD.a);
  return (diffuseAlbedo(baseColor, metallic, f0, terms) * indirectD.rgb + specularAlbedo(f0, terms) * indirectS) *
         visibility * frame.indirect.z;
}

// Light-count heat map: black 0, blue .. green .. red up to `scale` (frame.counts.w: one round's or one list's
// capacity), white past it; with scale 0 (brute force: every pixel takes every light) white wherever count > 0.
vec3 heatColor(uint count, uint scale) {
  if (scale == 0u) return vec3(count > 0u ? 1.0 : 0.0);
  float t = float(count) / float(max(scale, 1u));
  return t > 1.0 ? vec3(1.0) : t <= 0.0 ? vec3(0.0)
         : clamp(vec3(2.0 * t - 0.5, 1.0 - abs(2.0 * t - 1.0) * 1.5, 1.0 - 2.0 * t + 0.5), 0.0, 1.0);
}

struct SurfaceTerms {
  vec3 baseColor, N, emissive, indirect, indirectS;
  vec4 indirectD;
  float occlusion, roughness, metallic, depth, shadowSum;
  uint lightCount;
};

// What the pixel shows for debug view `view` (LUCENT_VIEW_*); `radiance` for the final image.
vec3 debugViewResult(uint view, vec3 radiance, SurfaceTerms t) {
  if (view == LUCENT_VIEW_ALBEDO) return t.baseColor;
  if (view == LUCENT_VIEW_NORMAL) return t.N * 0.5 + 0.5;
  if (view == LUCENT_VIEW_ROUGHNESS) return vec3(t.roughness);
  if (view == LUCENT_VIEW_METALLIC) return vec3(t.metallic);
  if (view == LUCENT_VIEW_EMISSIVE) return t.emissive;
  if (view == LUCENT_VIEW_DEPTH) return vec3(t.depth);
  if (view == LUCENT_VIEW_INDIRECT) return t.indirect;
  if (view == LUCENT_VIEW_INDIRECT_DIFFUSE) return t.indirectD.rgb;
  if (view == LUCENT_VIEW_INDIRECT_SPECULAR) return t.indirectS;
  if (view == LUCENT_VIEW_AMBIENT_OCCLUSION) return vec3(t.indirectD.a);
  if (view == LUCENT_VIEW_LIGHT_COUNT) return heatColor(t.lightCount, frame.counts.w);
  if (view == LUCENT_VIEW_SHADOW) return vec3(frame.counts.x > 0u ? t.shadowSum / float(frame.counts.x) : 1.0);
  return radiance;
}

// Keeps NaN/Inf (a degenerate texel, an absurd intensity) and values past half-float range out of HDR targets.
vec3 safeRadiance(vec3 v) { return any(isnan(v)) || any(isinf(v)) ? vec3(0.0) : min(v, vec3(65504.0)); }
