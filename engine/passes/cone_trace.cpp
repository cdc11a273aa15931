#include "passes/cone_trace.h"

#include "glsl/shared/bindings.h"
#include "glsl/shared/voxel.h"
#include "passes/targets.h"
#include "passes/voxel_mip.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {
namespace {

gl::ProgramDesc coneProgram(bool thinWalls, bool bricks) {
  std::vector<gl::Define> defines;
  if (thinWalls) defines.emplace_back(variant::thinWalls);
  if (bricks) defines.emplace_back(variant::directionalBricks);
  return {std::string("cone tracing") + (thinWalls ? ", thin walls" : "") + (bricks ? ", bricks" : ""),
          {"passes/cone_trace.comp"},
          defines};
}

}  // namespace

void readVoxelVolumes(PassBuilder& b, const Frame& frame) {
  b.read(traceRadiance(frame.settings));
  readVoxelDirectional(b, frame);
  if (frame.settings.voxel.thinWalls) b.read(Res::voxelWallFlags);
}

void createIndirectTargets(PassBuilder& b, const Frame& frame) {
  b.create(Res::indirectDiffuse, texture2D("indirect diffuse", GL_RGBA16F, frame.width, frame.height));
  b.create(Res::indirectSpecular, texture2D("indirect specular", GL_RGBA16F, frame.width, frame.height));
}

std::vector<gl::ProgramDesc> ConeTracePass::programs() const {
  return {coneProgram(false, false), coneProgram(true, false), coneProgram(false, true), coneProgram(true, true)};
}

ConeTracePass::ConeTracePass() : program_(coneProgram(false, false)) {}

void ConeTracePass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.read(coneInputNormal(frame));
  b.read(coneInputDepth(frame));
  readVoxelVolumes(b, frame);
  int d = frame.settings.cone.downsample;
  if (d > 1) {
    int w = (frame.width + d - 1) / d, h = (frame.height + d - 1) / d;
    b.create(Res::coneDiffuse, texture2D("cone-traced diffuse (downsampled)", GL_RGBA16F, w, h));
    b.create(Res::coneSpecular, texture2D("cone-traced specular (downsampled)", GL_RGBA16F, w, h));
  } else {
    createIndirectTargets(b, frame);
  }
}

void ConeTracePass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  bindVoxelTextures(frame);
  glBindTextureUnit(LUCENT_TEX_GBUFFER_NORMAL, r.texture(coneInputNormal(frame)).get());
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, r.texture(coneInputDepth(frame)).get());
  glBindSampler(LUCENT_TEX_GBUFFER_NORMAL, 0);
  glBindSampler(LUCENT_TEX_GBUFFER_DEPTH, 0);
  int d = frame.settings.cone.downsample;
  const gl::Texture& diffuse = r.texture(d > 1 ? Res::coneDiffuse : Res::indirectDiffuse);
  const gl::Texture& specular = r.texture(d > 1 ? Res::coneSpecular : Res::indirectSpecular);
  glBindImageTexture(LUCENT_IMG_INDIRECT_DIFFUSE, diffuse.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  glBindImageTexture(LUCENT_IMG_INDIRECT_SPECULAR, specular.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  bool thinWalls = frame.settings.voxel.thinWalls, bricks = frame.voxels->storage == LUCENT_STORAGE_BRICKS;
  int key = (thinWalls ? 1 : 0) | (bricks ? 2 : 0);
  if (key != 0 && !variants_.contains(key)) variants_.emplace(key, gl::Program(coneProgram(thinWalls, bricks)));
  const gl::Program& program = key != 0 ? variants_.at(key) : program_;
  glProgramUniform1i(program.get(), LUCENT_LOC_CONE_DOWNSAMPLE, d);
  program.use();
  GLuint w = static_cast<GLuint>((frame.width + d - 1) / d), h = static_cast<GLuint>((frame.height + d - 1) / d);
  glDispatchCompute((w + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, (h + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  ++frame.voxels->counters.coneTraces;
}

}  // namespace lucent
