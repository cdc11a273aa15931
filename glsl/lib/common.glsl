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
// texture for the mesh's texcoord `uv`; materialUvDelta maps a change of texcoord (a derivative), materialUvScale is
// the factor by which the map scales areas. A slot without a transform (flags.w) reads `uv` itself: on llvmpipe the
// implicit derivatives of even an identity-mapped coordinate differ from the varying's, and the raster G-buffer then
// leaves the visibility resolve's level of detail (VisibilityTest.TextureLevelOfDetailFollowsTheRasterizer: max
// 0.47 against 0.15).
bool materialUvTransformed(GpuMaterial m, uint slot) { return (m.flags.w & (1u << slot)) != 0u; }
vec2 materialUv(GpuMaterial m, uint slot, vec2 uv) {
  if (!materialUvTransformed(m, slot)) return uv;
  return vec2(dot(m.uvTransform[2u * slot].xyz, vec3(uv, 1.0)), dot(m.uvTransform[2u * slot + 1u].xyz, vec3(uv, 1.0)));
}
vec2 materialUvDelta(GpuMaterial m, uint slot, vec2 d) {
  if (!materialUvTransformed(m, slot)) return d;
  return vec2(dot(m.uvTransform[2u * slot].xy, d), dot(m.uvTransform[2u * slot + 1u].xy, d));
}
float materialUvScale(GpuMaterial m, uint slot) {
  vec2 a = m.uvTransform[2u * slot].xy, b = m.uvTransform[2u * slot + 1u].xy;
  return abs(a.x * b.y - a.y * b.x);
}

// PI comes from shared/lang.h (through shared/types.h), the same constant C++ uses.
