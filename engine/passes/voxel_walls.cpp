#include "passes/voxel_walls.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {

std::vector<gl::ProgramDesc> VoxelWallPass::programs() const {
  return {{"voxel walls base", {"passes/voxel_walls.comp"}, {variant::wallsBase}},
          {"voxel walls level", {"passes/voxel_walls.comp"}, {}},
          {"voxel wall flags", {"passes/voxel_walls.comp"}, {variant::wallsFlags}}};
}

VoxelWallPass::VoxelWallPass() : base_(programs()[0]), level_(programs()[1]), flags_(programs()[2]) {}

void VoxelWallPass::declare(PassBuilder& b, const Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  int half = v.resolution / 2;
  b.read(Res::voxelAlbedo);
  b.read(Res::voxelNormal);
  b.create(Res::voxelWalls,
           texture3D(fmt::format("voxel walls {}^3 + mips (RG32UI)", half), GL_RG32UI, half, v.directionalLevels));
  b.create(Res::voxelWallFlags,
           texture3D(fmt::format("voxel wall flags {}^3 + mips (RG32UI)", half), GL_RG32UI, half, v.directionalLevels));
}

void VoxelWallPass::execute(Frame& frame) {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  const gl::Texture &walls = r.texture(Res::voxelWalls), &flags = r.texture(Res::voxelWallFlags);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  bindVoxelBricks(frame);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, walls.get());
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, v.nearest.get());
  for (int level = 0; level < v.directionalLevels; ++level) {
    int size = std::max((v.resolution / 2) >> level, 1);
    GLuint groups = voxelGroups(size);
    glBindImageTexture(LUCENT_IMG_VOXEL_WALLS_OUT, walls.get(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
    if (level == 0) {
      base_.use();
    } else {
      glProgramUniform1i(level_.get(), LUCENT_LOC_SOURCE_LEVEL, level - 1);
      level_.use();
    }
    glDispatchCompute(groups, groups, groups);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
    // The flags of this level read only the walls just written; the next level's walls read them too.
    glBindImageTexture(LUCENT_IMG_VOXEL_WALLS_OUT, flags.get(), level, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
    glProgramUniform1i(flags_.get(), LUCENT_LOC_SOURCE_LEVEL, level);
    flags_.use();
    glDispatchCompute(groups, groups, groups);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);
}

}  // namespace lucent
