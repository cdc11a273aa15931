#include "voxel/voxel_debug_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

VoxelDebugPass::VoxelDebugPass() : program_("voxel debug view", {"passes/voxel_debug.comp"}) {}

void VoxelDebugPass::execute(Frame& frame) {
  const VoxelVolume& v = *frame.voxels;
  bindVoxelTextures(v);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, v.albedo.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, v.normal.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION, v.emission ? v.emission.get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_DEBUG_OUT, frame.targets.hdr.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(frame.targets.width) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP,
                    (static_cast<GLuint>(frame.targets.height) + LUCENT_CONE_GROUP - 1) / LUCENT_CONE_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
