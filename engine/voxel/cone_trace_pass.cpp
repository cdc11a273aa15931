#include "voxel/cone_trace_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

ConeTracePass::ConeTracePass() : program_("cone tracing", {"passes/cone_trace.comp"}) {}

void ConeTracePass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  bindVoxelTextures(*frame.voxels);
  const GLuint gbuffer[2] = {targets.normal.get(), targets.depth.get()};
  glBindTextureUnit(LUCENT_TEX_GBUFFER_NORMAL, gbuffer[0]);
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, gbuffer[1]);
  glBindSampler(LUCENT_TEX_GBUFFER_NORMAL, 0);
  glBindSampler(LUCENT_TEX_GBUFFER_DEPTH, 0);
  glBindImageTexture(LUCENT_IMG_INDIRECT_DIFFUSE, targets.indirectDiffuse.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_INDIRECT_SPECULAR, targets.indirectSpecular.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(targets.width) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    (static_cast<GLuint>(targets.height) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  ++frame.voxels->counters.coneTraces;
}

}  // namespace lucent
