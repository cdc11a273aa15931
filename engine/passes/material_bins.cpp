#include "passes/material_bins.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> MaterialBinPass::programs() const {
  return {{"material bins: count", {"passes/material_bins.comp"}, {variant::binsCount}},
          {"material bins: offsets", {"passes/material_bins.comp"}, {variant::binsOffsets}},
          {"material bins: scatter", {"passes/material_bins.comp"}, {variant::binsScatter}}};
}

MaterialBinPass::MaterialBinPass() : count_(programs()[0]), offsets_(programs()[1]), scatter_(programs()[2]) {}

void MaterialBinPass::declare(PassBuilder& b, const Frame& frame) const {
  size_t materials = std::max<size_t>(frame.scene.materialCount(), 1);
  size_t tiles = static_cast<size_t>((frame.width + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP) *
                 static_cast<size_t>((frame.height + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP);
  size_t perTile = std::min<size_t>(materials, LUCENT_BIN_GROUP * LUCENT_BIN_GROUP);
  b.read(Res::visibility);
  b.read(Res::depth);
  b.create(Res::materialBins, buffer("material bins", materials * sizeof(gpu::MaterialBin)));
  b.create(Res::materialTiles, buffer("tiles by material", tiles * perTile * 4));
}

void MaterialBinPass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  auto materials = static_cast<GLuint>(frame.scene.materialCount());
  unsigned bits = visibilityLayout(frame).primitiveBits;
  GLuint bins = r.buffer(Res::materialBins).get();
  glClearNamedBufferData(bins, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_BINS, bins);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_TILES, r.buffer(Res::materialTiles).get());
  glBindTextureUnit(LUCENT_TEX_VISIBILITY, r.texture(Res::visibility).get());
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, r.texture(Res::depth).get());
  auto groups = [](int pixels) { return static_cast<GLuint>((pixels + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP); };
  for (const gl::Program* program : {&count_, &offsets_, &scatter_}) {
    glProgramUniform1ui(program->get(), LUCENT_LOC_MATERIAL_COUNT, materials);
    if (program != &offsets_) glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, bits);
    glUseProgram(program->get());
    if (program == &offsets_)
      glDispatchCompute(1, 1, 1);
    else
      glDispatchCompute(groups(frame.width), groups(frame.height), 1);
    // The offsets also write the resolve's indirect dispatches.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
  }
}

}  // namespace lucent
