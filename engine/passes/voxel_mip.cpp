#include "passes/voxel_mip.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {

std::vector<gl::ProgramDesc> VoxelMipBuilder::programs() {
  return {{"voxel filter", {"passes/voxel_filter.comp"}, {}},
          {"voxel mip base", {"passes/voxel_mip_base.comp"}, {}},
          {"voxel mip level", {"passes/voxel_mip.comp"}, {}},
          {"voxel mip base, emission only", {"passes/voxel_mip_base.comp"}, {variant::mipEmission}}};
}

VoxelMipBuilder::VoxelMipBuilder()
    : filter_(programs()[0]), base_(programs()[1]), level_(programs()[2]), emissionBase_(programs()[3]) {}

void VoxelMipBuilder::buildFromEmission(Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  glBindTextureUnit(LUCENT_TEX_VOXEL_EMISSION_SOURCE, r.texture(Res::voxelEmission).get());
  glBindTextureUnit(LUCENT_TEX_VOXEL_ALBEDO_SOURCE, r.texture(Res::voxelAlbedo).get());
  glBindSampler(LUCENT_TEX_VOXEL_EMISSION_SOURCE, 0);
  glBindSampler(LUCENT_TEX_VOXEL_ALBEDO_SOURCE, 0);
  bindVoxelBricks(frame);
  GLuint directional[6];
  for (int d = 0; d < 6; ++d) {
    directional[d] = r.texture(Res::voxelDirectional, d).get();
    glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), directional[d], 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
  }
  emissionBase_.use();
  int half = v.resolution / 2;
  glDispatchCompute(voxelGroups(half), voxelGroups(half), voxelGroups(half));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  buildLevels(frame, directional);
}

void VoxelMipBuilder::build(Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);
  bindVoxelBricks(frame);  // the filter and the base level read the radiance through the page table
  MipFilter filter = frame.settings.voxel.mipFilter;
  if (filter != MipFilter::none) {
    glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, r.texture(Res::voxelRadiance).get());
    glBindImageTexture(LUCENT_IMG_VOXEL_FILTERED, r.texture(Res::voxelFiltered).get(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
    glProgramUniform1i(filter_.get(), LUCENT_LOC_FILTER_GAUSSIAN, filter == MipFilter::gaussian ? 1 : 0);
    filter_.use();
    glDispatchCompute(voxelGroups(v.resolution), voxelGroups(v.resolution), voxelGroups(v.resolution));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, r.texture(traceRadiance(frame.settings)).get());
  GLuint sources[6];
  for (int d = 0; d < 6; ++d) {
    sources[d] = r.texture(Res::voxelDirectional, d).get();
    glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), sources[d], 0, GL_TRUE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
  }
  base_.use();
  int half = v.resolution / 2;
  glDispatchCompute(voxelGroups(half), voxelGroups(half), voxelGroups(half));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  buildLevels(frame, sources);
}

// Levels 1.. of the six directional volumes from the level below.
void VoxelMipBuilder::buildLevels(Frame& frame, const GLuint* sources) const {
  const VoxelVolume& v = *frame.voxels;
  int half = v.resolution / 2;
  glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, sources);
  const GLuint noSamplers[6] = {0, 0, 0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, noSamplers);
  level_.use();
  for (int level = 1; level < v.directionalLevels; ++level) {
    for (int d = 0; d < 6; ++d)
      glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), sources[d], level, GL_TRUE, 0,
                         GL_WRITE_ONLY, GL_RGBA16F);
    glProgramUniform1i(level_.get(), LUCENT_LOC_SOURCE_LEVEL, level - 1);
    int size = std::max(half >> level, 1);
    glDispatchCompute(voxelGroups(size), voxelGroups(size), voxelGroups(size));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

void declareVoxelMipOutputs(PassBuilder& b, const Frame& frame, bool create) {
  const VoxelVolume& v = *frame.voxels;
  int r = v.resolution, half = r / 2;
  bool filtered = frame.settings.voxel.mipFilter != MipFilter::none;
  if (!create) {
    if (filtered) b.write(Res::voxelFiltered);
    b.write(Res::voxelDirectional);
    return;
  }
  if (filtered) b.create(Res::voxelFiltered, texture3D(fmt::format("voxel filtered radiance {}^3", r), GL_RGBA16F, r));
  ResourceDesc directional =
      texture3D(fmt::format("voxel directional 6 x {}^3 + mips", half), GL_RGBA16F, half, v.directionalLevels, 6);
  directional.clear = true;  // the bounce feedback gathers through them before the first mipmaps are built
  b.create(Res::voxelDirectional, directional);
}

void VoxelMipPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::voxelRadiance);
  declareVoxelMipOutputs(b, frame, true);
  b.setting(frame.settings.voxel.mipFilter);
}

void VoxelMipPass::execute(Frame& frame) {
  mips_.build(frame);
  ++frame.voxels->counters.mipBuilds;
}

}  // namespace lucent
