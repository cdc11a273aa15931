#version 450 core
// Depth pre-pass, fragment stage: depth only; alpha-masked materials cut the same holes as in the G-buffer. Two
// programs: LUCENT_ALPHA_MASKED for alpha-masked draws; the other has no discard and tests depth before the fragment
// stage, so hidden fragments are never shaded (a shader that may discard gets its depth test late).
#include "lib/common.glsl"

#ifndef LUCENT_ALPHA_MASKED
layout(early_fragment_tests) in;
#endif

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in vec2 texcoord;  // the base colour's set (the vertex stage chose it)
in float oneMinusAlpha;

void main() {
#ifdef LUCENT_ALPHA_MASKED
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  float alpha = (1.0 - oneMinusAlpha) * material.baseColorFactor.a * texture(baseColorTexture, materialUv(material, LUCENT_TEX_BASE_COLOR, texcoord.xyxy)).a;
  if (alpha < material.emissive.w) discard;
#endif
}
