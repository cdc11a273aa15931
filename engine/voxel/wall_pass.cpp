#include "voxel/wall_pass.h"

#include <algorithm>

#include "glsl/shared/bindings.h"

namespace lucent {

VoxelWallPass::VoxelWallPass()
    : base_("voxel walls base", {"passes/voxel_walls.comp"}, {"LUCENT_WALLS_BASE"}),
      level_("voxel walls level", {"passes/voxel_walls.comp"}),
      flags_("voxel wall flags", {"passes/voxel_walls.comp"}, {"LUCENT_WALLS_FLAGS"}) {}

void VoxelWallPass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, v.albedo.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, v.normal.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, v.walls.get());
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, v.nearest.get());
  for (int level = 0; level < v.directionalLevels; ++level) {
    int size = std::max((v.resolution / 2) >> level, 1);
    GLuint groups = voxelGroups(size);
    glBindImageTexture(LUCENT_IMG_VOXEL_WALLS_OUT, v.walls.get(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
    if (level == 0) {
      base_.use();
    } else {
      glProgramUniform1i(level_.get(), 0, level - 1);
      level_.use();
    }
    glDispatchCompute(groups, groups, groups);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    // The flags of this level read only the walls just written; the next level's walls read them too.
    glBindImageTexture(LUCENT_IMG_VOXEL_WALLS_OUT, v.wallFlags.get(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
    glProgramUniform1i(flags_.get(), 0, level);
    flags_.use();
    glDispatchCompute(groups, groups, groups);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);
  v.wallsValid = true;
}

}  // namespace lucent
