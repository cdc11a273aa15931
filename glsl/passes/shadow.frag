#version 450 core
// Shadow pass, fragment stage: depth only; alpha-masked materials cut holes in the shadow as in the G-buffer.
#include "lib/common.glsl"

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in vec2 texcoord;  // the base colour's set (the vertex stage chose it)
in float oneMinusAlpha;

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  if (material.flags.x == LUCENT_ALPHA_MASK) {
    float alpha = (1.0 - oneMinusAlpha) * material.baseColorFactor.a * texture(baseColorTexture, materialUv(material, LUCENT_TEX_BASE_COLOR, texcoord.xyxy)).a;
    if (alpha < material.emissive.w) discard;
  }
}
