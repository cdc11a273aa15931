#include "passes/voxel_bounce.h"

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {
namespace {

gl::ProgramDesc bounceProgram(bool thinWalls) {
  std::vector<gl::Define> defines = {variant::coneSkipBase};
  if (thinWalls) defines.emplace_back(variant::thinWalls);
  return {thinWalls ? "voxel second bounce, thin walls" : "voxel second bounce", {"passes/voxel_bounce.comp"},
          defines};
}

}  // namespace

std::vector<gl::ProgramDesc> VoxelBouncePass::programs() const {
  std::vector<gl::ProgramDesc> out = {bounceProgram(false), bounceProgram(true)};
  for (gl::ProgramDesc& d : VoxelMipBuilder::programs()) out.push_back(std::move(d));
  return out;
}

VoxelBouncePass::VoxelBouncePass() : bounce_(bounceProgram(false)) {}

void VoxelBouncePass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::voxelAlbedo);
  b.read(Res::voxelNormal);
  b.read(Res::voxelRadiance);
  b.read(Res::voxelDirectional);
  if (frame.settings.voxel.thinWalls) b.read(Res::voxelWallFlags);
  b.write(Res::voxelRadiance);
  declareVoxelMipOutputs(b, frame, false);
  // What shapes its cones (the uniforms of lib/cone_trace.glsl) and what they see beyond the volume.
  const ConeSettings& c = frame.settings.cone;
  b.setting(c.diffuseCones);
  b.setting(c.apertureScale);
  b.setting(c.stepFactor);
  b.setting(c.startOffset);
  b.setting(c.maxDistance);
  b.setting(c.surfaceLift);
  b.setting(c.sceneBounds);
  b.setting(c.occlusionThreshold);
  b.setting(frame.settings.render.background);
  b.setting(frame.settings.voxel.thinWalls);
}

void VoxelBouncePass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  bindVoxelTextures(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_RADIANCE, r.texture(Res::voxelRadiance).get(), 0, GL_TRUE, 0, GL_READ_WRITE,
                     GL_RGBA16F);
  // With voxel.thinWalls the bounce's cones keep to their side of thin walls too (else a lit room's second bounce
  // reaches the dark one).
  bool thinWalls = frame.settings.voxel.thinWalls;
  if (thinWalls && !thinWalls_) thinWalls_.emplace(bounceProgram(true));
  (thinWalls ? *thinWalls_ : bounce_).use();
  int resolution = frame.voxels->resolution;
  glDispatchCompute(voxelGroups(resolution), voxelGroups(resolution), voxelGroups(resolution));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  mips_.build(frame);
}

}  // namespace lucent
