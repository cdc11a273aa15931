#include "render/passes/gbuffer_resolve_pass.h"

#include <cstddef>
#include <cstdint>

#include "glsl/shared/bindings.h"

namespace lucent {

GBufferResolvePass::GBufferResolvePass() : program_("g-buffer resolve", {"passes/gbuffer_resolve.comp"}) {}

void GBufferResolvePass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_BINS, targets.materialBins.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_TILES, targets.materialTiles.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_VERTICES, frame.scene.vertexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_INDICES, frame.scene.indexBuffer().get());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, targets.materialBins.get());
  glBindTextureUnit(LUCENT_TEX_VISIBILITY, targets.visibility.get());
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, targets.depth.get());
  glBindImageTexture(LUCENT_IMG_GBUFFER_ALBEDO, targets.albedoStorage.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  glBindImageTexture(LUCENT_IMG_GBUFFER_NORMAL, targets.normal.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16);
  glBindImageTexture(LUCENT_IMG_GBUFFER_EMISSIVE, targets.emissive.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_R11F_G11F_B10F);
  glProgramUniform1ui(program_.get(), LUCENT_LOC_VISIBILITY_BITS, targets.visibilityPrimitiveBits);
  glUseProgram(program_.get());
  // Every material's dispatch, back to back: they write disjoint pixels. A material no pixel shows dispatches no
  // work groups. (The material units are rebound here, so later passes bind what they sample.)
  for (size_t m = 0; m < frame.scene.materialCount(); ++m) {
    frame.scene.bindMaterial(static_cast<int>(m));
    glProgramUniform1ui(program_.get(), LUCENT_LOC_MATERIAL_INDEX, static_cast<GLuint>(m));
    glDispatchComputeIndirect(
        static_cast<GLintptr>(m * sizeof(gpu::MaterialBin) + offsetof(gpu::MaterialBin, dispatch)));
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
