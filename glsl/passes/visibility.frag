#version 450 core
// Visibility G-buffer (render.gbuffer = visibility), fragment stage: the pixel's draw (index + 1; 0 is never
// written, sky pixels keep the cleared depth) and triangle within that draw (lib/visibility.glsl). Alpha-masked materials cut the same holes
// as in the depth pre-pass and the G-buffer; everything else about the surface is resolved later in compute
// (gbuffer_resolve.comp).
#include "lib/common.glsl"
#include "lib/visibility.glsl"

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_TRIANGLE_OFFSET) uniform uint triangleOffset;  // the chunk's first (render/draw_chunks.h)

in vec2 texcoord;
layout(location = 0) out uvec2 outVisibility;

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  if (material.flags.x == LUCENT_ALPHA_MASK) {
    float alpha = material.baseColorFactor.a * texture(baseColorTexture, texcoord).a;
    if (alpha < material.emissive.w) discard;
  }
  outVisibility = encodeVisibility(drawIndex, triangleOffset + uint(gl_PrimitiveID));  // an R32UI target keeps x only
}
