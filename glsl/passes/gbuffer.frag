#version 450 core
// G-buffer pass, fragment stage: samples the five glTF material textures and writes the thin G-buffer
// (formats and bytes per pixel in engine/passes/targets.h). Alpha-masked materials discard here.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/material.glsl"

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in VertexOut {
  vec3 normal;
  vec4 tangent;
  vec4 texcoord;
  vec3 position;
  vec4 oneMinusColor;
} vin;

layout(location = LUCENT_OUT_GBUFFER_ALBEDO) out vec4 outAlbedo;    // rgb base colour (sRGB-encoded storage), a occlusion
layout(location = LUCENT_OUT_GBUFFER_NORMAL) out vec4 outNormal;    // xy octahedral normal, z roughness, w metallic
layout(location = LUCENT_OUT_GBUFFER_EMISSIVE) out vec3 outEmissive;  // emitted radiance
#ifdef LUCENT_CONE_GBUFFER
// Forward shading's cone g-buffer (engine/passes/cone_gbuffer.h): the fragment's own depth, which forward.frag compares with
// its gl_FragCoord.z to tell whether the cones were traced for its surface (the same interpolation on both sides;
// against the depth buffer's value a fifth of Sponza's fragments differed by over 0.1 % on an H100).
layout(location = LUCENT_OUT_FRAGMENT_DEPTH) out float outFragmentDepth;
#endif

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  MaterialSample m = sampleMaterial(material, vin.normal, vin.tangent, vin.texcoord, 1.0 - vin.oneMinusColor, gl_FrontFacing);
  if (material.flags.x == LUCENT_ALPHA_MASK && m.baseColor.a < material.emissive.w) discard;
  outAlbedo = vec4(m.baseColor.rgb, m.occlusion);
  outNormal = vec4(encodeOctahedral(m.N), m.roughness, m.metallic);
  outEmissive = m.emissive;
#ifdef LUCENT_CONE_GBUFFER
  outFragmentDepth = gl_FragCoord.z;
#endif
}
