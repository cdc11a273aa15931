#include "render/passes/material_bin_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

MaterialBinPass::MaterialBinPass()
    : count_("material bins: count", {"passes/material_bins.comp"}, {"LUCENT_BINS_COUNT"}),
      offsets_("material bins: offsets", {"passes/material_bins.comp"}, {"LUCENT_BINS_OFFSETS"}),
      scatter_("material bins: scatter", {"passes/material_bins.comp"}, {"LUCENT_BINS_SCATTER"}) {}

void MaterialBinPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  auto materials = static_cast<GLuint>(frame.scene.materialCount());
  glClearNamedBufferData(targets.materialBins.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_BINS, targets.materialBins.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_TILES, targets.materialTiles.get());
  glBindTextureUnit(LUCENT_TEX_VISIBILITY, targets.visibility.get());
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, targets.depth.get());
  auto groups = [](int pixels) { return static_cast<GLuint>((pixels + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP); };
  for (const gl::Program* program : {&count_, &offsets_, &scatter_}) {
    glProgramUniform1ui(program->get(), LUCENT_LOC_MATERIAL_COUNT, materials);
    if (program != &offsets_)
      glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, targets.visibilityPrimitiveBits);
    glUseProgram(program->get());
    if (program == &offsets_)
      glDispatchCompute(1, 1, 1);
    else
      glDispatchCompute(groups(targets.width), groups(targets.height), 1);
    // The offsets also write the resolve's indirect dispatches.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
  }
}

}  // namespace lucent
