#version 450 core
// G-buffer pass, vertex stage: object to world to clip; world-space normal and tangent frame for the fragment.
#include "lib/common.glsl"

layout(location = LUCENT_ATTR_POSITION) in vec3 inPosition;
layout(location = LUCENT_ATTR_NORMAL) in vec3 inNormal;
layout(location = LUCENT_ATTR_TANGENT) in vec4 inTangent;
layout(location = LUCENT_ATTR_TEXCOORD) in vec2 inTexcoord;

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

invariant gl_Position;  // matches depth_prepass.vert exactly, for the GL_EQUAL depth test

out VertexOut {
  vec3 normal;
  vec4 tangent;
  vec2 texcoord;
} vout;

void main() {
  GpuDraw draw = draws[drawIndex];
  vec4 world = draw.model * vec4(inPosition, 1.0);  // same expression as depth_prepass.vert
  vout.normal = mat3(draw.normalMatrix) * inNormal;
  vout.tangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w);
  vout.texcoord = inTexcoord;
  gl_Position = frame.viewProjection * world;
}
