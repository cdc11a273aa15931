#include "render/passes/lighting_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

LightingPass::LightingPass() : program_("deferred lighting", {"passes/lighting.comp"}) {
  dummyShadowMaps_ = gl::Texture("no shadow maps", {GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, 1, 1, 1, 1});
  dummySampler_ = gl::Sampler("no shadow maps comparison");
  dummySampler_.set(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  dummySampler_.set(GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
}

void LightingPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  const GLuint textures[4] = {targets.albedo.get(), targets.normal.get(), targets.emissive.get(), targets.depth.get()};
  glBindTextures(LUCENT_TEX_GBUFFER_ALBEDO, 4, textures);
  const GLuint noSamplers[4] = {0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_GBUFFER_ALBEDO, 4, noSamplers);
  bool shadows = frame.settings.shadow.enabled && frame.shadows.depth;
  glBindTextureUnit(LUCENT_TEX_SHADOW_MAPS, shadows ? frame.shadows.depth.get() : dummyShadowMaps_.get());
  glBindSampler(LUCENT_TEX_SHADOW_MAPS, shadows ? frame.shadows.compareSampler.get() : dummySampler_.get());
  glBindImageTexture(LUCENT_IMG_HDR, targets.hdr.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  program_.use();
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  glDispatchCompute((static_cast<GLuint>(targets.width) + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP,
                    (static_cast<GLuint>(targets.height) + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
