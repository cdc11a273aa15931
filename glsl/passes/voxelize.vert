#version 450 core
// Voxelization, vertex stage: object to world; the geometry stage projects each triangle into the volume.
#include "lib/common.glsl"

layout(location = LUCENT_ATTR_POSITION) in vec3 inPosition;
layout(location = LUCENT_ATTR_NORMAL) in vec3 inNormal;
layout(location = LUCENT_ATTR_TEXCOORD) in vec2 inTexcoord;
layout(location = LUCENT_ATTR_TEXCOORD1) in vec2 inTexcoord1;
layout(location = LUCENT_ATTR_COLOR) in vec4 inColor;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

out VertexOut {
  vec3 world;
  vec3 normal;
  vec4 texcoord;  // xy TEXCOORD_0, zw TEXCOORD_1
  vec4 oneMinusColor;  // lib/vertex_color.glsl
} vout;

void main() {
  GpuDraw draw = draws[drawIndex];
  vout.world = (draw.model * vec4(inPosition, 1.0)).xyz;
  vout.normal = mat3(draw.normalMatrix) * inNormal;
  vout.texcoord = vec4(inTexcoord, inTexcoord1);
  vout.oneMinusColor = 1.0 - inColor;
  gl_Position = vec4(0.0);
}
