#version 450 core
// Visibility G-buffer (render.gbuffer = visibility), fragment stage: the pixel's draw (index + 1; 0 is never
// written, sky pixels keep the cleared depth) and triangle within that draw (lib/visibility.glsl). Alpha-masked
// materials cut the same holes as in the depth pre-pass and the G-buffer; everything else about the surface is
// resolved later in compute (gbuffer_resolve.comp). Two programs, as in depth_prepass.frag: LUCENT_ALPHA_MASKED for
// alpha-masked draws, the other without discard and with the depth test before the fragment stage.
#include "lib/common.glsl"
#include "lib/visibility.glsl"

#ifndef LUCENT_ALPHA_MASKED
layout(early_fragment_tests) in;
#endif

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_TRIANGLE_OFFSET) uniform uint triangleOffset;  // the chunk's first (render/draw_chunks.h)

in vec2 texcoord;  // the base colour's set (the vertex stage chose it)
in float oneMinusAlpha;
layout(location = LUCENT_OUT_COLOR) out uvec2 outVisibility;

void main() {
#ifdef LUCENT_ALPHA_MASKED
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  float alpha = (1.0 - oneMinusAlpha) * material.baseColorFactor.a * texture(baseColorTexture, materialUv(material, LUCENT_TEX_BASE_COLOR, texcoord.xyxy)).a;
  if (alpha < material.emissive.w) discard;
#endif
  outVisibility = encodeVisibility(drawIndex, triangleOffset + uint(gl_PrimitiveID));  // an R32UI target keeps x only
}
