#include "voxel/cone_trace_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

ConeTracePass::ConeTracePass() : program_("cone tracing", {"passes/cone_trace.comp"}) {}

void ConeTracePass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  bindVoxelTextures(*frame.voxels);
  const GLuint gbuffer[2] = {targets.coneInputNormal().get(), targets.coneInputDepth().get()};
  glBindTextureUnit(LUCENT_TEX_GBUFFER_NORMAL, gbuffer[0]);
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, gbuffer[1]);
  glBindSampler(LUCENT_TEX_GBUFFER_NORMAL, 0);
  glBindSampler(LUCENT_TEX_GBUFFER_DEPTH, 0);
  // Downsampled (cone.downsample > 1): one trace per block into the small targets; ConeUpsamplePass fills the rest.
  int d = frame.settings.cone.downsample;
  const gl::Texture& diffuse = d > 1 ? targets.coneDiffuse : targets.indirectDiffuse;
  const gl::Texture& specular = d > 1 ? targets.coneSpecular : targets.indirectSpecular;
  glBindImageTexture(LUCENT_IMG_INDIRECT_DIFFUSE, diffuse.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_INDIRECT_SPECULAR, specular.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  if (frame.voxels->wallFlags && !thinWalls_)
    thinWalls_.emplace("cone tracing, thin walls", std::vector<std::string>{"passes/cone_trace.comp"},
                       std::vector<std::string>{"LUCENT_THIN_WALLS"});
  const gl::Program& program = frame.voxels->wallFlags ? *thinWalls_ : program_;
  glProgramUniform1i(program.get(), LUCENT_LOC_CONE_DOWNSAMPLE, d);
  program.use();
  GLuint w = static_cast<GLuint>((targets.width + d - 1) / d), h = static_cast<GLuint>((targets.height + d - 1) / d);
  glDispatchCompute((w + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, (h + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  ++frame.voxels->counters.coneTraces;
}

}  // namespace lucent
