// Declarations every pass shares: the frame uniforms and the scene's storage buffers.
#pragma once
#include "shared/bindings.h"
#include "shared/types.h"

layout(std140, binding = LUCENT_UBO_FRAME) uniform FrameBlock { FrameUniforms frame; };

layout(std430, binding = LUCENT_SSBO_DRAWS) readonly buffer DrawBlock { GpuDraw draws[]; };
layout(std430, binding = LUCENT_SSBO_MATERIALS) readonly buffer MaterialBlock { GpuMaterial materials[]; };
layout(std430, binding = LUCENT_SSBO_LIGHTS) readonly buffer LightBlock { GpuLight lights[]; };
layout(std430, binding = LUCENT_SSBO_SHADOW_VIEWS) readonly buffer ShadowViewBlock { GpuShadowView shadowViews[]; };

// KHR_texture_transform (GpuMaterial.uvTransform): where material slot `slot` (a LUCENT_TEX_* unit, 0..4) reads its
// texture for the mesh's texcoords `uv` (xy TEXCOORD_0, zw TEXCOORD_1: the set the slot reads, flags.w bit 8 + slot);
// materialUvDelta maps a change of texcoords (a derivative), materialUvScale is the factor by which the map scales
// areas. A slot without a transform (flags.w) reads its set itself: on llvmpipe the implicit derivatives of even an
// identity-mapped coordinate differ from the varying's, and the raster G-buffer then leaves the visibility resolve's
// level of detail (VisibilityTest.TextureLevelOfDetailFollowsTheRasterizer: max 0.47 against 0.15).
bool materialUvTransformed(GpuMaterial m, uint slot) { return (m.flags.w & (1u << slot)) != 0u; }
vec2 materialUvSet(GpuMaterial m, uint slot, vec4 uv) { return (m.flags.w & (256u << slot)) != 0u ? uv.zw : uv.xy; }
vec2 materialUv(GpuMaterial m, uint slot, vec4 uvs) {
  vec2 uv = materialUvSet(m, slot, uvs);
  if (!materialUvTransformed(m, slot)) return uv;
  return vec2(dot(m.uvTransform[2u * slot].xyz, vec3(uv, 1.0)), dot(m.uvTransform[2u * slot + 1u].xyz, vec3(uv, 1.0)));
}
vec2 materialUvDelta(GpuMaterial m, uint slot, vec4 ds) {
  vec2 d = materialUvSet(m, slot, ds);
  if (!materialUvTransformed(m, slot)) return d;
  return vec2(dot(m.uvTransform[2u * slot].xy, d), dot(m.uvTransform[2u * slot + 1u].xy, d));
}
float materialUvScale(GpuMaterial m, uint slot) {
  vec2 a = m.uvTransform[2u * slot].xy, b = m.uvTransform[2u * slot + 1u].xy;
  return abs(a.x * b.y - a.y * b.x);
}

// PI comes from shared/lang.h (through shared/types.h), the same constant C++ uses.
