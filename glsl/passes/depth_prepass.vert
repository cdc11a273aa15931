#version 450 core
// Depth pre-pass, vertex stage: the same transform as gbuffer.vert (both invariant), so the G-buffer pass can test
// depth for equality and shade each pixel once.
#include "lib/common.glsl"

layout(location = LUCENT_ATTR_POSITION) in vec3 inPosition;
layout(location = LUCENT_ATTR_TEXCOORD) in vec2 inTexcoord;
layout(location = LUCENT_ATTR_TEXCOORD1) in vec2 inTexcoord1;
layout(location = LUCENT_ATTR_COLOR) in vec4 inColor;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

out vec2 texcoord;  // the set the base colour reads (its alpha test's only texture)
out float oneMinusAlpha;  // 1 - COLOR_0's alpha, which multiplies the base colour's (lib/vertex_color.glsl)
invariant gl_Position;

void main() {
  texcoord = materialUvSet(materials[draws[drawIndex].indices.x], LUCENT_TEX_BASE_COLOR, vec4(inTexcoord, inTexcoord1));
  oneMinusAlpha = 1.0 - inColor.a;
  gl_Position = frame.viewProjection * (draws[drawIndex].model * vec4(inPosition, 1.0));
}
