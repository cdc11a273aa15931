#include "voxel/voxelize_pass.h"

#include "glsl/shared/bindings.h"

#ifndef GL_CONSERVATIVE_RASTERIZATION_NV
#define GL_CONSERVATIVE_RASTERIZATION_NV 0x9346
#endif

namespace lucent {

VoxelizePass::VoxelizePass()
    : program_("voxelize", {"passes/voxelize.vert", "passes/voxelize.geom", "passes/voxelize.frag"}),
      framebuffer_("voxelize (no attachments)") {}

void VoxelizePass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  const GLuint zero = 0;
  bool partial = v.geometryValid && v.regionPending;
  glm::ivec3 lo(0), hi(v.resolution);
  if (partial) {
    lo = v.regionMin;
    hi = v.regionMax;
    glm::ivec3 size = hi - lo;
    for (const gl::Texture* t : {&v.albedo, &v.normal, &v.emission})
      if (*t)
        glClearTexSubImage(t->get(), 0, lo.x, lo.y, lo.z, size.x, size.y, size.z, GL_RED_INTEGER, GL_UNSIGNED_INT,
                           &zero);
  } else {
    for (const gl::Texture* t : {&v.albedo, &v.normal, &v.emission})
      if (*t) glClearTexImage(t->get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
  }
  glProgramUniform3i(program_.get(), LUCENT_LOC_VOXEL_REGION_MIN, lo.x, lo.y, lo.z);
  glProgramUniform3i(program_.get(), LUCENT_LOC_VOXEL_REGION_MAX, hi.x, hi.y, hi.z);
  Bounds region;
  region.extend(v.min + glm::vec3(lo) * v.voxelSize);
  region.extend(v.min + glm::vec3(hi) * v.voxelSize);
  glNamedFramebufferParameteri(framebuffer_.get(), GL_FRAMEBUFFER_DEFAULT_WIDTH, v.resolution);
  glNamedFramebufferParameteri(framebuffer_.get(), GL_FRAMEBUFFER_DEFAULT_HEIGHT, v.resolution);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
  glViewport(0, 0, v.resolution, v.resolution);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (v.conservativeMode == LUCENT_CONSERVATIVE_HARDWARE) glEnable(GL_CONSERVATIVE_RASTERIZATION_NV);
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, v.albedo.get(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, v.normal.get(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION, v.emission ? v.emission.get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_STATS, v.stats.get());
  v.counters.drawsVoxelized += frame.scene.drawAll(program_.get(), false, [&](const DrawItem& draw) {
    // A partial pass skips draws that cannot reach the region.
    return partial && (glm::any(glm::lessThan(draw.worldBounds.max, region.min)) ||
                       glm::any(glm::greaterThan(draw.worldBounds.min, region.max)));
  });
  if (v.conservativeMode == LUCENT_CONSERVATIVE_HARDWARE) glDisable(GL_CONSERVATIVE_RASTERIZATION_NV);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  v.geometryValid = true;
  v.regionPending = false;
  v.lightingValid = false;
  ++(partial ? v.counters.partialVoxelizations : v.counters.voxelizations);
}

}  // namespace lucent
