#include "render/passes/lighting_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

LightingPass::LightingPass() : program_("deferred lighting", {"passes/lighting.comp"}) {}

void LightingPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  const GLuint textures[4] = {targets.albedo.get(), targets.normal.get(), targets.emissive.get(), targets.depth.get()};
  glBindTextures(LUCENT_TEX_GBUFFER_ALBEDO, 4, textures);
  const GLuint noSamplers[4] = {0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_GBUFFER_ALBEDO, 4, noSamplers);
  glBindImageTexture(LUCENT_IMG_HDR, targets.hdr.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  program_.use();
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  glDispatchCompute((static_cast<GLuint>(targets.width) + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP,
                    (static_cast<GLuint>(targets.height) + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
