#include "passes/voxel_mip.h"

#include <algorithm>
#include <vector>

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

namespace lucent {

std::vector<gl::ProgramDesc> VoxelMipBuilder::programs() {
  return {{"voxel filter", {"passes/voxel_filter.comp"}, {}},
          {"voxel mip base", {"passes/voxel_mip_base.comp"}, {}},
          {"voxel mip level", {"passes/voxel_mip.comp"}, {}},
          {"voxel mip base, emission only", {"passes/voxel_mip_base.comp"}, {variant::mipEmission}},
          {"voxel mip level from the brick pools", {"passes/voxel_mip.comp"}, {variant::mipFromPool}},
          {"voxel mip base, bricks", {"passes/voxel_mip_base.comp"}, {variant::directionalBricks}},
          {"voxel mip base, emission only, bricks",
           {"passes/voxel_mip_base.comp"},
           {variant::mipEmission, variant::directionalBricks}}};
}

VoxelMipBuilder::VoxelMipBuilder()
    : filter_(programs()[0]),
      base_(programs()[1]),
      level_(programs()[2]),
      emissionBase_(programs()[3]),
      fromPool_(programs()[4]),
      baseBricks_(programs()[5]),
      emissionBaseBricks_(programs()[6]) {}

namespace {
bool inBricks(const Frame& frame) { return frame.resources.has(Res::voxelDirectionalPool); }
}  // namespace

// Level 0 (the dense volumes' or the pools' cells) from `base`, whose sources are bound, then the levels above.
void VoxelMipBuilder::buildBase(Frame& frame, const gl::Program& base) const {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  bool bricks = inBricks(frame);
  if (bricks) {
    const gl::Texture& table = r.texture(Res::voxelDirectionalBricks);
    if (table.get() != uploadedTable_ || v.directionalBricks.version != uploadedVersion_) {
      int n = v.directionalBricks.bricksPerSide;
      glTextureSubImage3D(table.get(), 0, 0, 0, 0, n, n, n, GL_RED_INTEGER, GL_UNSIGNED_INT,
                          v.directionalBricks.pages.data());
      std::vector<uint32_t> list = brickList(v.directionalBricks);
      glNamedBufferSubData(r.buffer(Res::voxelDirectionalBrickList).get(), 0, static_cast<GLsizeiptr>(list.size() * 4),
                           list.data());
      uploadedTable_ = table.get();
      uploadedVersion_ = v.directionalBricks.version;
    }
    glBindTextureUnit(LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS, table.get());
    glBindSampler(LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_DIRECTIONAL_BRICK_LIST,
                     r.buffer(Res::voxelDirectionalBrickList).get());
  } else {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_DIRECTIONAL_BRICK_LIST, v.noBrickList.get());
  }
  Res level0 = bricks ? Res::voxelDirectionalPool : Res::voxelDirectional;
  for (int d = 0; d < 6; ++d)
    glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), r.texture(level0, d).get(), 0, GL_TRUE, 0,
                       GL_WRITE_ONLY, GL_RGBA16F);
  base.use();
  if (bricks) {
    uint64_t groups = static_cast<uint64_t>(v.directionalBricks.capacity()) * LUCENT_CELL_GROUPS;
    auto x = static_cast<GLuint>(std::min<uint64_t>(groups, 65535u));
    glDispatchCompute(x, static_cast<GLuint>((groups + x - 1) / x), 1);
  } else {
    GLuint g = voxelGroups(v.resolution / 2);
    glDispatchCompute(g, g, g);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  buildLevels(frame);
}

void VoxelMipBuilder::bindNormals(Frame& frame) {
  glBindTextureUnit(LUCENT_TEX_VOXEL_NORMAL_SOURCE, frame.resources.texture(Res::voxelNormal).get());
  glBindSampler(LUCENT_TEX_VOXEL_NORMAL_SOURCE, 0);
}

void VoxelMipBuilder::buildFromEmission(Frame& frame) const {
  const FrameResources& r = frame.resources;
  glBindTextureUnit(LUCENT_TEX_VOXEL_EMISSION_SOURCE, r.texture(Res::voxelEmission).get());
  glBindTextureUnit(LUCENT_TEX_VOXEL_ALBEDO_SOURCE, r.texture(Res::voxelAlbedo).get());
  glBindSampler(LUCENT_TEX_VOXEL_EMISSION_SOURCE, 0);
  glBindSampler(LUCENT_TEX_VOXEL_ALBEDO_SOURCE, 0);
  bindVoxelBricks(frame);
  bindNormals(frame);
  buildBase(frame, inBricks(frame) ? emissionBaseBricks_ : emissionBase_);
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
  bindNormals(frame);
  buildBase(frame, inBricks(frame) ? baseBricks_ : base_);
}

// The levels above level 0 of the six directional volumes, each from the level below: dense, levels 1.. of the same
// textures; bricks, the mipmapped textures' first level from the pools, then theirs.
void VoxelMipBuilder::buildLevels(Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  bool bricks = inBricks(frame);
  GLuint textures[6], pools[6];
  for (int d = 0; d < 6; ++d) {
    textures[d] = r.texture(Res::voxelDirectional, d).get();
    pools[d] = bricks ? r.texture(Res::voxelDirectionalPool, d).get() : 0;
  }
  const GLuint noSamplers[6] = {0, 0, 0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, noSamplers);
  int half = v.resolution / 2;
  // Dense: texture level L is directional level L. Bricks: texture level L is directional level L + 1.
  int first = bricks ? 0 : 1, shift = bricks ? 1 : 0;
  for (int level = first; level < v.directionalLevels - shift; ++level) {
    bool fromPools = bricks && level == 0;
    glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, fromPools ? pools : textures);
    for (int d = 0; d < 6; ++d)
      glBindImageTexture(static_cast<GLuint>(LUCENT_IMG_VOXEL_MIP_OUT + d), textures[d], level, GL_TRUE, 0,
                         GL_WRITE_ONLY, GL_RGBA16F);
    const gl::Program& program = fromPools ? fromPool_ : level_;
    program.use();
    if (!fromPools) glProgramUniform1i(program.get(), LUCENT_LOC_SOURCE_LEVEL, level - 1);
    int size = std::max(half >> (level + shift), 1);
    glDispatchCompute(voxelGroups(size), voxelGroups(size), voxelGroups(size));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

void declareVoxelMipOutputs(PassBuilder& b, const Frame& frame, bool create) {
  const VoxelVolume& v = *frame.voxels;
  int r = v.resolution, half = r / 2;
  bool filtered = frame.settings.voxel.mipFilter != MipFilter::none;
  bool bricks = v.storage == LUCENT_STORAGE_BRICKS;
  if (!create) {
    if (filtered) b.write(Res::voxelFiltered);
    b.write(Res::voxelDirectional);
    if (bricks) b.write(Res::voxelDirectionalPool);
    return;
  }
  if (filtered) b.create(Res::voxelFiltered, texture3D(fmt::format("voxel filtered radiance {}^3", r), GL_RGBA16F, r));
  // Cleared: the bounce feedback gathers through them before the first mipmaps are built.
  if (!bricks) {
    ResourceDesc directional =
        texture3D(fmt::format("voxel directional 6 x {}^3 + mips", half), GL_RGBA16F, half, v.directionalLevels, 6);
    directional.clear = true;
    b.create(Res::voxelDirectional, directional);
    return;
  }
  const BrickMap& map = v.directionalBricks;
  ResourceDesc levels = texture3D(fmt::format("voxel directional 6 x {}^3 + mips (levels 1..)", half / 2), GL_RGBA16F,
                                  std::max(half / 2, 1), std::max(v.directionalLevels - 1, 1), 6);
  levels.clear = true;
  b.create(Res::voxelDirectional, levels);
  glm::ivec3 extent = map.poolBricks * LUCENT_DIRECTIONAL_CELL;
  ResourceDesc pool =
      texture3D(fmt::format("voxel directional level 0 pool 6 x {} bricks", map.capacity()), GL_RGBA16F, 1, 1, 6);
  pool.texture.width = extent.x, pool.texture.height = extent.y, pool.texture.depth = extent.z;
  pool.clear = true;
  b.create(Res::voxelDirectionalPool, pool);
  b.create(Res::voxelDirectionalBricks,
           texture3D(fmt::format("voxel directional page table {}^3 bricks (r32ui)", map.bricksPerSide), GL_R32UI,
                     map.bricksPerSide));
  b.create(Res::voxelDirectionalBrickList,
           buffer("voxel directional brick list", static_cast<size_t>(map.capacity()) * 4));
}

void readVoxelDirectional(PassBuilder& b, const Frame& frame) {
  b.read(Res::voxelDirectional);
  if (frame.voxels->storage == LUCENT_STORAGE_BRICKS) {
    b.read(Res::voxelDirectionalPool);
    b.read(Res::voxelDirectionalBricks);
  }
}

void VoxelMipPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::voxelRadiance);
  b.read(Res::voxelNormal);  // the first level sees each voxel's light from its lit side only
  declareVoxelMipOutputs(b, frame, true);
  b.setting(frame.settings.voxel.mipFilter);
}

void VoxelMipPass::execute(Frame& frame) {
  mips_.build(frame);
  ++frame.voxels->counters.mipBuilds;
}

}  // namespace lucent
