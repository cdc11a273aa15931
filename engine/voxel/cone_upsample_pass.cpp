#include "voxel/cone_upsample_pass.h"

#include <utility>

#include "glsl/shared/bindings.h"

namespace lucent {

ConeUpsamplePass::ConeUpsamplePass() : program_("cone upsampling", {"passes/cone_upsample.comp"}) {}

void ConeUpsamplePass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  const std::pair<GLuint, const gl::Texture*> inputs[] = {{LUCENT_TEX_GBUFFER_NORMAL, &targets.coneInputNormal()},
                                                          {LUCENT_TEX_GBUFFER_DEPTH, &targets.coneInputDepth()},
                                                          {LUCENT_TEX_CONE_DIFFUSE, &targets.coneDiffuse},
                                                          {LUCENT_TEX_CONE_SPECULAR, &targets.coneSpecular}};
  for (const auto& [unit, texture] : inputs) {
    glBindTextureUnit(unit, texture->get());
    glBindSampler(unit, 0);  // texelFetch only
  }
  glBindImageTexture(LUCENT_IMG_INDIRECT_DIFFUSE, targets.indirectDiffuse.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_INDIRECT_SPECULAR, targets.indirectSpecular.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  glProgramUniform1i(program_.get(), LUCENT_LOC_CONE_DOWNSAMPLE, frame.settings.cone.downsample);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(targets.width) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    (static_cast<GLuint>(targets.height) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
