#version 450 core
// Shadow pass, vertex stage: world to the light's clip space (one layer of the shadow-map array per light).
#include "lib/common.glsl"

layout(location = LUCENT_ATTR_POSITION) in vec3 inPosition;
layout(location = LUCENT_ATTR_TEXCOORD) in vec2 inTexcoord;
layout(location = LUCENT_ATTR_TEXCOORD1) in vec2 inTexcoord1;
layout(location = LUCENT_ATTR_COLOR) in vec4 inColor;

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_SHADOW_LAYER) uniform uint shadowLayer;

out vec2 texcoord;  // the set the base colour reads (its alpha test's only texture)
out float oneMinusAlpha;  // 1 - COLOR_0's alpha, which multiplies the base colour's (lib/vertex_color.glsl)

void main() {
  texcoord = materialUvSet(materials[draws[drawIndex].indices.x], LUCENT_TEX_BASE_COLOR, vec4(inTexcoord, inTexcoord1));
  oneMinusAlpha = 1.0 - inColor.a;
  gl_Position = shadowViews[shadowLayer].viewProjection * (draws[drawIndex].model * vec4(inPosition, 1.0));
}
