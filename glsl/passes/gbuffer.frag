#version 450 core
// G-buffer pass, fragment stage: samples the five glTF material textures and writes the thin G-buffer
// (formats and bytes per pixel in engine/render/passes/gbuffer_pass.h). Alpha-masked materials discard here.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/material.glsl"

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in VertexOut {
  vec3 normal;
  vec4 tangent;
  vec2 texcoord;
  vec3 position;
} vin;

layout(location = 0) out vec4 outAlbedo;    // rgb base colour (sRGB-encoded storage), a occlusion
layout(location = 1) out vec4 outNormal;    // xy octahedral normal, z roughness, w metallic
layout(location = 2) out vec3 outEmissive;  // emitted radiance

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  MaterialSample m = sampleMaterial(material, vin.normal, vin.tangent, vin.texcoord, gl_FrontFacing);
  if (material.flags.x == LUCENT_ALPHA_MASK && m.baseColor.a < material.emissive.w) discard;
  outAlbedo = vec4(m.baseColor.rgb, m.occlusion);
  outNormal = vec4(encodeOctahedral(m.N), m.roughness, m.metallic);
  outEmissive = m.emissive;
}
