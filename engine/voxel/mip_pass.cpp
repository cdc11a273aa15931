#include "voxel/mip_pass.h"

#include <algorithm>

#include "glsl/shared/bindings.h"

namespace lucent {

VoxelMipPass::VoxelMipPass()
    : filter_("voxel filter", {"passes/voxel_filter.comp"}),
      base_("voxel mip base", {"passes/voxel_mip_base.comp"}),
      level_("voxel mip level", {"passes/voxel_mip.comp"}),
      bounce_("voxel second bounce", {"passes/voxel_bounce.comp"}, {"LUCENT_CONE_SKIP_BASE"}) {}

void VoxelMipPass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  buildMips(v);
  if (frame.settings.voxel.bounces >= 2) {
    bindVoxelTextures(v);
    glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, v.albedo.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, v.normal.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
    glBindImageTexture(LUCENT_IMG_VOXEL_RADIANCE, v.radiance.get(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA16F);
    // With voxel.thinWalls the bounce's cones keep to their side of thin walls too (else a lit room's second bounce
    // reaches the dark one).
    if (v.wallFlags && !thinWallsBounce_)
      thinWallsBounce_.emplace("voxel second bounce, thin walls", std::vector<std::string>{"passes/voxel_bounce.comp"},
                               std::vector<std::string>{"LUCENT_CONE_SKIP_BASE", "LUCENT_THIN_WALLS"});
    (v.wallFlags ? *thinWallsBounce_ : bounce_).use();
    glDispatchCompute(voxelGroups(v.resolution), voxelGroups(v.resolution), voxelGroups(v.resolution));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    buildMips(v);
  }
  v.lightingValid = true;
  ++v.counters.mipBuilds;
}

void VoxelMipPass::buildMips(VoxelVolume& v) {
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);
  if (v.filtered) {
    glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, v.radiance.get());
    glBindImageTexture(0, v.filtered.get(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glProgramUniform1i(filter_.get(), 0, v.mipFilter == MipFilter::gaussian ? 1 : 0);
    filter_.use();
    glDispatchCompute(voxelGroups(v.resolution), voxelGroups(v.resolution), voxelGroups(v.resolution));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, v.traceRadiance().get());
  for (int d = 0; d < 6; ++d)
    glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), v.directional[static_cast<size_t>(d)].get(),
                       0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  base_.use();
  int half = v.resolution / 2;
  glDispatchCompute(voxelGroups(half), voxelGroups(half), voxelGroups(half));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);

  GLuint sources[6];
  for (int d = 0; d < 6; ++d) sources[d] = v.directional[static_cast<size_t>(d)].get();
  glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, sources);
  const GLuint noSamplers[6] = {0, 0, 0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, noSamplers);
  level_.use();
  for (int level = 1; level < v.directionalLevels; ++level) {
    for (int d = 0; d < 6; ++d)
      glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), sources[d], level, GL_TRUE, 0,
                         GL_WRITE_ONLY, GL_RGBA16F);
    glProgramUniform1i(level_.get(), 0, level - 1);
    int size = std::max(half >> level, 1);
    glDispatchCompute(voxelGroups(size), voxelGroups(size), voxelGroups(size));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
