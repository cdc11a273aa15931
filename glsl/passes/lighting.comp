#version 450 core
// Deferred direct lighting in a compute shader: one thread per pixel reconstructs the surface from the G-buffer and
// sums every punctual light through the glTF BRDF, with PCF shadows for lights that own shadow-map layers, plus
// emission. Writes linear HDR radiance. Debug views replace the result with one G-buffer channel.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/brdf.glsl"
#include "lib/lights.glsl"
#include "lib/shadows.glsl"

layout(local_size_x = LUCENT_LIGHTING_GROUP, local_size_y = LUCENT_LIGHTING_GROUP) in;

layout(binding = LUCENT_TEX_GBUFFER_ALBEDO) uniform sampler2D gbufferAlbedo;
layout(binding = LUCENT_TEX_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = LUCENT_TEX_GBUFFER_EMISSIVE) uniform sampler2D gbufferEmissive;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_TEX_INDIRECT_DIFFUSE) uniform sampler2D indirectDiffuseTexture;
layout(binding = LUCENT_TEX_INDIRECT_SPECULAR) uniform sampler2D indirectSpecularTexture;
layout(binding = LUCENT_IMG_HDR, rgba16f) uniform writeonly image2D hdrImage;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (pixel.x >= size.x || pixel.y >= size.y) return;

  float depth = texelFetch(gbufferDepth, pixel, 0).r;
  uint view = frame.counts.y;
  if (depth <= 0.0) {  // reversed depth cleared to 0: nothing was drawn here
    imageStore(hdrImage, pixel, vec4(view == LUCENT_VIEW_FINAL ? frame.background.rgb : vec3(0.0), 1.0));
    return;
  }
  vec4 albedoOcclusion = texelFetch(gbufferAlbedo, pixel, 0);
  vec4 normalRoughMetal = texelFetch(gbufferNormal, pixel, 0);
  vec3 emissive = texelFetch(gbufferEmissive, pixel, 0).rgb;
  vec3 N = decodeOctahedral(normalRoughMetal.xy);
  float roughness = normalRoughMetal.z, metallic = normalRoughMetal.w;

  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  vec3 position = world.xyz / world.w;
  vec3 V = normalize(frame.cameraPosition.xyz - position);
  if (frame.cameraPosition.w > 0.0) V = -frame.cameraPosition.xyz;  // orthographic: w flags a view direction

  vec3 radiance = emissive;
  float shadowSum = 0.0;
  for (uint i = 0u; i < frame.counts.x; ++i) {
    GpuLight light = lights[i];
    LightSample s = sampleLight(light, position);
    if (dot(N, s.L) <= 0.0 || max(s.irradiance.r, max(s.irradiance.g, s.irradiance.b)) <= 0.0) continue;
    float visible = shadowFactor(light, position, N, s.distance, frame.shadow.y, frame.shadow.x, frame.shadow.z);
    shadowSum += visible;
    radiance += evaluateBrdfCosine(N, V, s.L, albedoOcclusion.rgb, metallic, roughness) * s.irradiance * visible;
  }

  // Cone-traced indirect light: diffuse irradiance / pi times the diffuse albedo, specular radiance times the
  // Fresnel of the view angle; the material's occlusion texture and (optionally) cone AO scale both.
  vec4 indirectD = vec4(0.0);
  vec3 indirectS = vec3(0.0), indirect = vec3(0.0);
  if (frame.indirect.x > 0.0) {
    indirectD = texelFetch(indirectDiffuseTexture, pixel, 0);
    indirectS = texelFetch(indirectSpecularTexture, pixel, 0).rgb;
    vec3 f0 = mix(vec3(0.04), albedoOcclusion.rgb, metallic);
    vec3 F = fresnelSchlick(f0, max(dot(N, V), 0.0));
    float visibility = albedoOcclusion.a * (1.0 - frame.indirect.y * indirectD.a);
    indirect = ((1.0 - F) * (1.0 - metallic) * albedoOcclusion.rgb * indirectD.rgb + F * indirectS) * visibility *
               frame.indirect.z;
    radiance += indirect;
  }

  vec3 result = radiance;
  if (view == LUCENT_VIEW_ALBEDO) result = albedoOcclusion.rgb;
  else if (view == LUCENT_VIEW_NORMAL) result = N * 0.5 + 0.5;
  else if (view == LUCENT_VIEW_ROUGHNESS) result = vec3(roughness);
  else if (view == LUCENT_VIEW_METALLIC) result = vec3(metallic);
  else if (view == LUCENT_VIEW_EMISSIVE) result = emissive;
  else if (view == LUCENT_VIEW_DEPTH) result = vec3(depth);
  else if (view == LUCENT_VIEW_INDIRECT) result = indirect;
  else if (view == LUCENT_VIEW_INDIRECT_DIFFUSE) result = indirectD.rgb;
  else if (view == LUCENT_VIEW_INDIRECT_SPECULAR) result = indirectS;
  else if (view == LUCENT_VIEW_AMBIENT_OCCLUSION) result = vec3(indirectD.a);
  else if (view == LUCENT_VIEW_SHADOW) result = vec3(frame.counts.x > 0u ? shadowSum / float(frame.counts.x) : 1.0);
  // Keep NaN/Inf (a degenerate G-buffer texel, an absurd intensity) out of the HDR image.
  if (any(isnan(result)) || any(isinf(result))) result = vec3(0.0);
  imageStore(hdrImage, pixel, vec4(min(result, vec3(65504.0)), 1.0));
}
