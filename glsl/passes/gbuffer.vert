#version 450 core
// G-buffer pass and forward shading, vertex stage: object to world to clip; world-space position, normal and
// tangent frame for the fragment. Forward shading with MSAA interpolates at the centroid (LUCENT_FORWARD), so a
// fragment's shading point lies inside its triangle even where the pixel centre does not.
#include "lib/common.glsl"

layout(location = LUCENT_ATTR_POSITION) in vec3 inPosition;
layout(location = LUCENT_ATTR_NORMAL) in vec3 inNormal;
layout(location = LUCENT_ATTR_TANGENT) in vec4 inTangent;
layout(location = LUCENT_ATTR_TEXCOORD) in vec2 inTexcoord;
layout(location = LUCENT_ATTR_TEXCOORD1) in vec2 inTexcoord1;
layout(location = LUCENT_ATTR_COLOR) in vec4 inColor;

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

invariant gl_Position;  // matches depth_prepass.vert exactly, for the GL_EQUAL depth test

#ifdef LUCENT_FORWARD
#define LUCENT_INTERPOLATION centroid
#else
#define LUCENT_INTERPOLATION
#endif
out VertexOut {
  LUCENT_INTERPOLATION vec3 normal;
  LUCENT_INTERPOLATION vec4 tangent;
  LUCENT_INTERPOLATION vec4 texcoord;  // xy TEXCOORD_0, zw TEXCOORD_1
  LUCENT_INTERPOLATION vec3 position;
  LUCENT_INTERPOLATION vec4 oneMinusColor;  // COLOR_0, as 1 - colour (lib/vertex_color.glsl)
} vout;

void main() {
  GpuDraw draw = draws[drawIndex];
  vec4 world = draw.model * vec4(inPosition, 1.0);  // same expression as depth_prepass.vert
  vout.normal = mat3(draw.normalMatrix) * inNormal;
  vout.tangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w);
  vout.texcoord = vec4(inTexcoord, inTexcoord1);
  vout.position = world.xyz / world.w;
  vout.oneMinusColor = 1.0 - inColor;
  gl_Position = frame.viewProjection * world;
}
