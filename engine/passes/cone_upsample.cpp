#include "passes/cone_upsample.h"

#include "glsl/shared/bindings.h"
#include "glsl/shared/voxel.h"
#include "passes/cone_trace.h"
#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> ConeUpsamplePass::programs() const {
  return {{"cone upsampling", {"passes/cone_upsample.comp"}, {}}};
}

ConeUpsamplePass::ConeUpsamplePass() : program_(programs()[0]) {}

void ConeUpsamplePass::declare(PassBuilder& b, const Frame& frame) const {
  for (Res r : {coneInputNormal(frame), coneInputDepth(frame), Res::coneDiffuse, Res::coneSpecular}) b.read(r);
  createIndirectTargets(b, frame);
}

void ConeUpsamplePass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  const std::pair<GLuint, Res> inputs[] = {{LUCENT_TEX_GBUFFER_NORMAL, coneInputNormal(frame)},
                                           {LUCENT_TEX_GBUFFER_DEPTH, coneInputDepth(frame)},
                                           {LUCENT_TEX_CONE_DIFFUSE, Res::coneDiffuse},
                                           {LUCENT_TEX_CONE_SPECULAR, Res::coneSpecular}};
  for (const auto& [unit, texture] : inputs) {
    glBindTextureUnit(unit, r.texture(texture).get());
    glBindSampler(unit, 0);  // texelFetch only
  }
  glBindImageTexture(LUCENT_IMG_INDIRECT_DIFFUSE, r.texture(Res::indirectDiffuse).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_INDIRECT_SPECULAR, r.texture(Res::indirectSpecular).get(), 0, GL_FALSE, 0,
                     GL_WRITE_ONLY, GL_RGBA16F);
  glProgramUniform1i(program_.get(), LUCENT_LOC_CONE_DOWNSAMPLE, frame.settings.cone.downsample);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(frame.width) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    (static_cast<GLuint>(frame.height) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
