#include "passes/voxel_debug.h"

#include "glsl/shared/bindings.h"
#include "glsl/shared/voxel.h"
#include "passes/cone_trace.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {

std::vector<gl::ProgramDesc> VoxelDebugPass::programs() const {
  return {{"voxel debug view", {"passes/voxel_debug.comp"}, {}},
          {"voxel debug view, bricks", {"passes/voxel_debug.comp"}, {variant::directionalBricks}}};
}

VoxelDebugPass::VoxelDebugPass() : program_(programs()[0]) {}

void VoxelDebugPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.read(Res::voxelAlbedo);
  b.read(Res::voxelNormal);
  if (frame.voxels->hasEmission) b.read(Res::voxelEmission);
  readVoxelVolumes(b, frame);
  b.write(Res::hdr);
}

void VoxelDebugPass::execute(Frame& frame) {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  bindVoxelTextures(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  bindVoxelBricks(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION,
                     r.has(Res::voxelEmission) ? r.texture(Res::voxelEmission).get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_DEBUG_OUT, r.texture(Res::hdr).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  bool bricks = frame.voxels->storage == LUCENT_STORAGE_BRICKS;
  if (bricks && !bricks_) bricks_.emplace(programs()[1]);
  (bricks ? *bricks_ : program_).use();
  glDispatchCompute((static_cast<GLuint>(frame.width) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    (static_cast<GLuint>(frame.height) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
