#version 450 core
// Forward shading (Forward+ with LUCENT_LIGHT_GRID over tiles, clustered forward over clusters, or every light):
// after the depth pre-pass, each visible fragment evaluates its material and sums its cell's lights through the
// same BRDF, shadows and light format as deferred shading, plus emission and (LUCENT_FORWARD_GI) cone-traced
// indirect light: from the compute cone passes for opaque draws, traced per fragment for blended ones. What
// deferred shading cannot do: MSAA (the targets are multisampled; this runs once per pixel per triangle) and
// alpha-blended materials, drawn after the opaque ones, back to front, with premultiplied output
// (ONE, ONE_MINUS_SRC_ALPHA).
#include "lib/common.glsl"
#include "lib/brdf.glsl"
#include "lib/lights.glsl"
#include "lib/shadows.glsl"
#include "lib/shading.glsl"
#include "lib/material.glsl"
#ifdef LUCENT_LIGHT_GRID
#include "lib/light_grid.glsl"
#endif
#ifdef LUCENT_FORWARD_GI
#include "lib/cone_trace.glsl"
// Opaque and masked draws read the indirect light the compute cone passes traced over their pixel, where the
// cone g-buffer holds their surface (its depth at the pixel centre is theirs). Fragments of another surface (with
// MSAA, the far side of an edge pixel) and blended draws, behind which that surface lies, trace their own.
layout(location = LUCENT_LOC_FORWARD_TRACED) uniform int tracedPerPixel;
layout(binding = LUCENT_TEX_INDIRECT_DIFFUSE) uniform sampler2D indirectDiffuseTexture;
layout(binding = LUCENT_TEX_INDIRECT_SPECULAR) uniform sampler2D indirectSpecularTexture;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D coneFragmentDepth;  // gbuffer.frag's gl_FragCoord.z
#endif

// The pass writes no depth (the pre-pass did), so testing depth before shading is exact even for alpha-masked
// materials that discard, and occluded fragments are never shaded.
layout(early_fragment_tests) in;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in VertexOut {
  centroid vec3 normal;
  centroid vec4 tangent;
  centroid vec4 texcoord;
  centroid vec3 position;
  centroid vec4 oneMinusColor;
} vin;

layout(location = LUCENT_OUT_COLOR) out vec4 outColor;  // premultiplied linear radiance, alpha

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  MaterialSample m = sampleMaterial(material, vin.normal, vin.tangent, vin.texcoord, 1.0 - vin.oneMinusColor, gl_FrontFacing);
  if (material.flags.x == LUCENT_ALPHA_MASK && m.baseColor.a < material.emissive.w) discard;
  vec3 position = vin.position;
  vec3 V = frame.cameraPosition.w > 0.0 ? -frame.cameraPosition.xyz : normalize(frame.cameraPosition.xyz - position);
  vec3 radiance = m.emissive;
  float shadowSum = 0.0;
  uint lightCount;
#ifdef LUCENT_LIGHT_GRID
  uint cell = gridCellOf(ivec2(gl_FragCoord.xy), -(frame.view * vec4(position, 1.0)).z);
  radiance += shadeGridCell(cell, position, m.N, V, m.baseColor.rgb, m.metallic, m.roughness, shadowSum, lightCount);
#else
  lightCount = frame.counts.x;
  for (uint i = 0u; i < lightCount; ++i)
    radiance += shadeLight(i, position, m.N, V, m.baseColor.rgb, m.metallic, m.roughness, shadowSum);
#endif
  SurfaceTerms terms;
  terms.indirectD = vec4(0.0);
  terms.indirectS = vec3(0.0);
  terms.indirect = vec3(0.0);
#ifdef LUCENT_FORWARD_GI
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  // The same surface: the cone g-buffer's fragment at this pixel had this depth (reversed, near / distance) within
  // 0.1 % of the distance; the surfaces on two sides of an edge are far apart in comparison. (Against the depth
  // buffer's value at 1e-5 a third of Sponza's fragments fell back on an H100, at 1e-3 a fifth: docs/HISTORY.md.
  // On llvmpipe none does.)
  float coneZ = texelFetch(coneFragmentDepth, pixel, 0).r;
  if (tracedPerPixel != 0 && abs(coneZ - gl_FragCoord.z) <= 1e-3 * gl_FragCoord.z) {
    terms.indirectD = texelFetch(indirectDiffuseTexture, pixel, 0);
    terms.indirectS = texelFetch(indirectSpecularTexture, pixel, 0).rgb;
  } else {
    terms.indirectD = traceDiffuseCones(position, m.N);
    terms.indirectS = traceSpecularCone(position, m.N, V, m.roughness);
  }
  terms.indirect =
      composeIndirect(terms.indirectD, terms.indirectS, m.N, V, m.baseColor.rgb, m.metallic, m.roughness, m.occlusion);
  radiance += terms.indirect;
#endif
  terms.baseColor = m.baseColor.rgb;
  terms.occlusion = m.occlusion;
  terms.N = m.N;
  terms.roughness = m.roughness;
  terms.metallic = m.metallic;
  terms.emissive = m.emissive;
  terms.depth = gl_FragCoord.z;
  terms.shadowSum = shadowSum;
  terms.lightCount = lightCount;
  float alpha = material.flags.x == LUCENT_ALPHA_BLEND ? clamp(m.baseColor.a, 0.0, 1.0) : 1.0;
  outColor = vec4(safeRadiance(debugViewResult(frame.counts.y, radiance, terms)) * alpha, alpha);
}
