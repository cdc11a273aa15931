#include "passes/voxelize.h"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "voxel/voxel_volume.h"

#ifndef GL_CONSERVATIVE_RASTERIZATION_NV
#define GL_CONSERVATIVE_RASTERIZATION_NV 0x9346
#endif

namespace lucent {

namespace {

gl::ProgramDesc rasterProgram() {
  return {"voxelize", {"passes/voxelize.vert", "passes/voxelize.geom", "passes/voxelize.frag"}, {}};
}
gl::ProgramDesc computeProgram(int slots, bool large) {
  std::vector<gl::Define> defines = {{variant::voxelGroupSlots, slots}};
  if (large) defines.emplace_back(variant::voxelizeLarge);
  return {large ? "voxelize compute large triangles" : "voxelize compute", {"passes/voxelize_compute.comp"}, defines};
}
int groupSlots(const Frame& frame) {
  int slots = frame.settings.voxel.groupAverageSlots;
  return slots >= 0 ? slots : frame.voxels->resolution >= 512 ? 0 : 64;  // automatic: VoxelSettings explains
}

}  // namespace

std::vector<gl::ProgramDesc> VoxelizePass::programs() const {
  std::vector<gl::ProgramDesc> out = {rasterProgram(), {"voxel clear", {"passes/voxel_clear.comp"}, {}}};
  for (int slots : {0, 64, 128, 256, 512})
    for (bool large : {false, true}) out.push_back(computeProgram(slots, large));
  return out;
}

VoxelizePass::VoxelizePass()
    : program_(rasterProgram()),
      clear_({"voxel clear", {"passes/voxel_clear.comp"}, {}}),
      framebuffer_("voxelize (no attachments)") {}

void VoxelizePass::declare(PassBuilder& b, const Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  int r = v.resolution;
  b.create(Res::voxelAlbedo, voxelVolumeDesc(v, "albedo", GL_R32UI, "r32ui"));
  b.create(Res::voxelNormal, voxelVolumeDesc(v, "normal", GL_R32UI, "r32ui"));
  if (v.hasEmission) b.create(Res::voxelEmission, voxelVolumeDesc(v, "emission", GL_R32UI, "r32ui"));
  if (v.storage == LUCENT_STORAGE_BRICKS) {
    int n = r / LUCENT_BRICK_SIZE;
    b.create(Res::voxelBricks, texture3D(fmt::format("voxel page table {}^3 bricks (r32ui)", n), GL_R32UI, n));
    b.create(Res::voxelBrickList, buffer("voxel brick list", static_cast<size_t>(v.bricks.capacity()) * 4));
  }
  if (frame.settings.voxel.voxelizer == Voxelizer::compute) {
    // Per draw a header (the indirect dispatch and count of its large triangles) and room for all its triangles.
    size_t words = 0;
    for (const DrawItem& draw : frame.scene.draws()) words += 4 + draw.indexCount / 3;
    b.create(Res::voxelLargeTriangles, buffer("compute voxelizer: large-triangle lists", words * sizeof(uint32_t)));
  }
  // Moved nodes change what is voxelized only inside the volume (Renderer::setNodeWorld records the region).
  if (v.regionPending) b.read(Res::geometry);
  const VoxelSettings& s = frame.settings.voxel;
  b.setting(s.voxelizer);
  b.setting(s.conservative);
  b.setting(s.exactCoverage);
  b.setting(s.groupAverageSlots);
  b.setting(s.volumeSize);
  b.setting(s.volumeCenter);
  if (s.revoxelizeEveryFrame) b.everyFrame();
}

namespace {
// A partial pass skips draws that cannot reach the region.
bool outside(const DrawItem& draw, const Bounds& region) {
  return glm::any(glm::lessThan(draw.worldBounds.max, region.min)) ||
         glm::any(glm::greaterThan(draw.worldBounds.min, region.max));
}
}  // namespace

void VoxelizePass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  bool partial = !frame.fullRun && v.regionPending;
  glm::ivec3 lo(0), hi(v.resolution);
  if (partial) {
    lo = v.regionMin;
    hi = v.regionMax;
  }
  bool useCompute = frame.settings.voxel.voxelizer == Voxelizer::compute;
  int slots = groupSlots(frame);
  if (useCompute && (!compute_ || slots != computeSlots_)) {
    compute_ = gl::Program(computeProgram(slots, false));
    computeLarge_ = gl::Program(computeProgram(slots, true));
    computeSlots_ = slots;
  }
  for (GLuint program : {program_.get(), compute_ ? compute_.get() : 0u, computeLarge_ ? computeLarge_.get() : 0u})
    if (program) {
      glProgramUniform3i(program, LUCENT_LOC_VOXEL_REGION_MIN, lo.x, lo.y, lo.z);
      glProgramUniform3i(program, LUCENT_LOC_VOXEL_REGION_MAX, hi.x, hi.y, hi.z);
    }
  Bounds region;
  region.extend(v.min + glm::vec3(lo) * v.voxelSize);
  region.extend(v.min + glm::vec3(hi) * v.voxelSize);
  const FrameResources& r = frame.resources;
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_WRITE,
                     GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_WRITE,
                     GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION,
                     r.has(Res::voxelEmission) ? r.texture(Res::voxelEmission).get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_STATS, v.stats.get());
  if (r.has(Res::voxelBricks)) {
    const gl::Texture& table = r.texture(Res::voxelBricks);
    if (table.get() != uploadedTable_ || v.bricks.version != uploadedVersion_) {
      int n = v.bricks.bricksPerSide;
      glTextureSubImage3D(table.get(), 0, 0, 0, 0, n, n, n, GL_RED_INTEGER, GL_UNSIGNED_INT, v.bricks.pages.data());
      std::vector<uint32_t> list = brickList(v.bricks);
      glNamedBufferSubData(r.buffer(Res::voxelBrickList).get(), 0, static_cast<GLsizeiptr>(list.size() * 4),
                           list.data());
      uploadedTable_ = table.get();
      uploadedVersion_ = v.bricks.version;
    }
  }
  bindVoxelBricks(frame);
  // Clear the region in compute (voxel_clear.comp says why), then voxelize into it.
  glProgramUniform3i(clear_.get(), LUCENT_LOC_VOXEL_REGION_MIN, lo.x, lo.y, lo.z);
  glProgramUniform3i(clear_.get(), LUCENT_LOC_VOXEL_REGION_MAX, hi.x, hi.y, hi.z);
  clear_.use();
  glm::uvec3 extent = glm::uvec3(hi - lo);
  if (!partial && v.storage == LUCENT_STORAGE_BRICKS)
    dispatchVoxels(v);  // the whole volume: only its bricks (voxel_clear.comp)
  else
    glDispatchCompute((extent.x + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP,
                      (extent.y + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP,
                      (extent.z + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  if (useCompute)
    compute(frame, partial, region);
  else
    rasterize(frame, partial, region);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  v.regionPending = false;
  ++(partial ? v.counters.partialVoxelizations : v.counters.voxelizations);
}

void VoxelizePass::rasterize(Frame& frame, bool partial, const Bounds& region) {
  VoxelVolume& v = *frame.voxels;
  glNamedFramebufferParameteri(framebuffer_.get(), GL_FRAMEBUFFER_DEFAULT_WIDTH, v.resolution);
  glNamedFramebufferParameteri(framebuffer_.get(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, v.resolution);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glViewport(0, 0, v.resolution, v.resolution);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (v.conservativeMode == LUCENT_CONSERVATIVE_HARDWARE) glEnable(GL_CONSERVATIVE_RASTERIZATION_NV);
  v.counters.drawsVoxelized += frame.scene.drawAll(
      program_.get(), false, [&](const DrawItem& draw) { return partial && outside(draw, region); });
  if (v.conservativeMode == LUCENT_CONSERVATIVE_HARDWARE) glDisable(GL_CONSERVATIVE_RASTERIZATION_NV);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void VoxelizePass::compute(Frame& frame, bool partial, const Bounds& region) {
  VoxelVolume& v = *frame.voxels;
  const GpuScene& scene = frame.scene;
  // The draws to voxelize, each with a header (uvec4: the indirect dispatch and count of its large triangles) and
  // a region of the list with room for all its triangles, so no draw's dispatch waits for another's.
  std::vector<const DrawItem*> draws;
  std::vector<uint32_t> listStart;
  uint32_t listed = 0;
  for (const DrawItem& draw : scene.draws()) {
    if ((partial && outside(draw, region)) || draw.indexCount < 3) continue;
    draws.push_back(&draw);
    listStart.push_back(listed);
    listed += draw.indexCount / 3;
  }
  if (draws.empty()) return;
  size_t headerWords = 4 * draws.size();
  const gl::Buffer& large = frame.resources.buffer(Res::voxelLargeTriangles);
  std::vector<uint32_t> headers(headerWords, 0);
  for (size_t i = 0; i < draws.size(); ++i) headers[4 * i + 2] = 1;  // no work groups yet, none listed
  glNamedBufferSubData(large.get(), 0, static_cast<GLsizeiptr>(headerWords * sizeof(uint32_t)), headers.data());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_VERTICES, scene.vertexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_INDICES, scene.indexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_LARGE_TRIANGLES, large.get());
  auto setDraw = [&](const gl::Program& program, size_t i) {
    const DrawItem& draw = *draws[i];
    scene.bindMaterial(draw.material);
    glProgramUniform1ui(program.get(), LUCENT_LOC_DRAW_INDEX, draw.drawIndex);
    glProgramUniform3ui(program.get(), LUCENT_LOC_VOXEL_TRIANGLES, draw.firstIndex, draw.indexCount / 3,
                        draw.baseVertex);
    glProgramUniform2ui(program.get(), LUCENT_LOC_VOXEL_LARGE_REGION, static_cast<GLuint>(i),
                        static_cast<GLuint>(headerWords + listStart[i]));
  };
  // The draws' image atomics commute: no barrier between them.
  compute_.use();
  for (size_t i = 0; i < draws.size(); ++i) {
    setDraw(compute_, i);
    GLuint groups = (draws[i]->indexCount / 3 + LUCENT_VOXELIZE_GROUP - 1) / LUCENT_VOXELIZE_GROUP;
    GLuint x = std::min<GLuint>(groups, 65535u);
    glDispatchCompute(x, (groups + x - 1) / x, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
  computeLarge_.use();
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, large.get());
  for (size_t i = 0; i < draws.size(); ++i) {
    setDraw(computeLarge_, i);
    glDispatchComputeIndirect(static_cast<GLintptr>(i * 4 * sizeof(uint32_t)));
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  v.counters.drawsVoxelized += draws.size();
}

}  // namespace lucent
