#include "render/passes/tonemap_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

ToneMapPass::ToneMapPass() : program_("tone map", {"passes/tonemap.comp"}) {}

void ToneMapPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  glBindTextureUnit(LUCENT_TEX_HDR, targets.hdr.get());
  glBindSampler(LUCENT_TEX_HDR, 0);
  glBindImageTexture(LUCENT_IMG_LDR, targets.ldr.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(targets.width) + LUCENT_TONEMAP_GROUP - 1) / LUCENT_TONEMAP_GROUP,
                    (static_cast<GLuint>(targets.height) + LUCENT_TONEMAP_GROUP - 1) / LUCENT_TONEMAP_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
