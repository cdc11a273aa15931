#include "passes/targets.h"

#include <algorithm>
#include <bit>

#include "glsl/shared/bindings.h"
#include "platform/gl_info.h"
#include "render/frame_graph.h"

namespace lucent {

VisibilityLayout visibilityLayout(const Frame& frame) {
  VisibilityLayout layout;
  if (!usesVisibilityGBuffer(frame.settings)) return layout;
  // Draw and triangle share one 32-bit word when the draws and the largest draw's triangles fit (half the bytes the
  // hardware path writes per fragment, and what the compute rasterizer's 32-bit atomics need), else two.
  uint32_t triangles = 1;
  for (const DrawItem& draw : frame.scene.draws()) triangles = std::max(triangles, draw.indexCount / 3);
  auto bits = std::max(static_cast<unsigned>(std::bit_width(triangles - 1)), 1u);
  auto drawBits = static_cast<unsigned>(std::bit_width(frame.scene.draws().size()));  // index + 1, up to the count
  bool fits = bits + drawBits <= 32;
  layout.primitiveBits = frame.settings.render.visibilityPacking && fits ? bits : 0;
  layout.computeRaster = layout.primitiveBits > 0 && frame.settings.render.rasterizer == VisibilityRasterizer::compute;
  layout.rasterInt64 = layout.computeRaster && frame.settings.render.rasterInt64 &&
                       hasExtension("GL_NV_shader_atomic_int64") && hasExtension("GL_ARB_gpu_shader_int64");
  return layout;
}

ResourceDesc hdrDesc(const Frame& frame) { return texture2D("hdr", GL_RGBA16F, frame.width, frame.height); }

ResourceDesc depthDesc(const Frame& frame) {
  if (frame.settings.render.shading == ShadingPath::forward)
    return texture2D("forward depth", GL_DEPTH_COMPONENT32F, frame.width, frame.height);
  // The compute rasterizer's resolve writes depth with image stores, which depth formats do not take.
  if (visibilityLayout(frame).computeRaster)
    return texture2D("g-buffer depth (R32F)", GL_R32F, frame.width, frame.height);
  return texture2D("g-buffer depth", GL_DEPTH_COMPONENT32F, frame.width, frame.height);
}

ResourceDesc gbufferDesc(const Frame& frame, Res r) {
  if (r == Res::gbufferAlbedo) return texture2D("g-buffer albedo", GL_SRGB8_ALPHA8, frame.width, frame.height);
  if (r == Res::gbufferNormal) return texture2D("g-buffer normal", GL_RGBA16, frame.width, frame.height);
  return texture2D("g-buffer emissive", GL_R11F_G11F_B10F, frame.width, frame.height);
}

bool forwardMsaa(const Frame& frame) {
  return frame.settings.render.shading == ShadingPath::forward && frame.msaaSamples > 1;
}

int forwardSamples(const Frame& frame) {
  if (!forwardMsaa(frame) || !frame.resources.has(Res::forwardDepth)) return 1;
  GLint actual = 1;
  glGetTextureLevelParameteriv(frame.resources.texture(Res::forwardDepth).get(), 0, GL_TEXTURE_SAMPLES, &actual);
  return actual;
}

ResourceDesc forwardColorDesc(const Frame& frame) {
  return texture2D(fmt::format("forward radiance {}x MSAA", frame.msaaSamples), GL_RGBA16F, frame.width, frame.height,
                   frame.msaaSamples);
}

ResourceDesc forwardDepthDesc(const Frame& frame) {
  return texture2D(fmt::format("forward depth {}x MSAA", frame.msaaSamples), GL_DEPTH_COMPONENT32F, frame.width,
                   frame.height, frame.msaaSamples);
}

std::vector<std::pair<GLenum, Res>> gbufferAttachments() {
  return {{GL_COLOR_ATTACHMENT0 + LUCENT_OUT_GBUFFER_ALBEDO, Res::gbufferAlbedo},
          {GL_COLOR_ATTACHMENT0 + LUCENT_OUT_GBUFFER_NORMAL, Res::gbufferNormal},
          {GL_COLOR_ATTACHMENT0 + LUCENT_OUT_GBUFFER_EMISSIVE, Res::gbufferEmissive},
          {GL_DEPTH_ATTACHMENT, Res::depth}};
}

std::vector<std::pair<GLenum, Res>> forwardAttachments(const Frame& frame) {
  const GLenum color = GL_COLOR_ATTACHMENT0 + LUCENT_OUT_COLOR;
  if (forwardMsaa(frame)) return {{color, Res::forwardColor}, {GL_DEPTH_ATTACHMENT, Res::forwardDepth}};
  return {{color, Res::hdr}, {GL_DEPTH_ATTACHMENT, Res::depth}};
}

void bindIndirectLight(const Frame& frame) {
  bool traced = tracesCones(frame);
  glBindTextureUnit(LUCENT_TEX_INDIRECT_DIFFUSE,
                    traced ? frame.resources.texture(Res::indirectDiffuse).get() : frame.blackTexture);
  glBindTextureUnit(LUCENT_TEX_INDIRECT_SPECULAR,
                    traced ? frame.resources.texture(Res::indirectSpecular).get() : frame.blackTexture);
  glBindSampler(LUCENT_TEX_INDIRECT_DIFFUSE, 0);
  glBindSampler(LUCENT_TEX_INDIRECT_SPECULAR, 0);
  frame.scene.bindBrdfAlbedo();  // what the BRDF's lobes make of that light
}

Res sceneDepth(const Frame& frame) { return forwardMsaa(frame) ? Res::forwardDepth : Res::depth; }

Res coneInputNormal(const Frame& frame) {
  return frame.settings.render.shading == ShadingPath::forward ? Res::coneNormal : Res::gbufferNormal;
}

Res coneInputDepth(const Frame& frame) {
  return frame.settings.render.shading == ShadingPath::forward ? Res::coneDepth : Res::depth;
}

}  // namespace lucent
