#include "passes/gbuffer_resolve.h"

#include <cstddef>

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> GBufferResolvePass::programs() const {
  return {{"g-buffer resolve", {"passes/gbuffer_resolve.comp"}, {}}};
}

GBufferResolvePass::GBufferResolvePass() : program_(programs()[0]) {}

void GBufferResolvePass::declare(PassBuilder& b, const Frame& frame) const {
  for (Res r : {Res::materialBins, Res::materialTiles, Res::visibility, Res::depth}) b.read(r);
  for (Res r : {Res::gbufferAlbedo, Res::gbufferNormal, Res::gbufferEmissive}) b.create(r, gbufferDesc(frame, r));
  b.create(Res::gbufferAlbedoStorage, textureView("g-buffer albedo (RGBA8 view)", Res::gbufferAlbedo, GL_RGBA8));
}

void GBufferResolvePass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  GLuint bins = r.buffer(Res::materialBins).get();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_BINS, bins);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIAL_TILES, r.buffer(Res::materialTiles).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_VERTICES, frame.scene.vertexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_INDICES, frame.scene.indexBuffer().get());
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, bins);
  glBindTextureUnit(LUCENT_TEX_VISIBILITY, r.texture(Res::visibility).get());
  glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, r.texture(Res::depth).get());
  glBindImageTexture(LUCENT_IMG_GBUFFER_ALBEDO, r.texture(Res::gbufferAlbedoStorage).get(), 0, GL_FALSE, 0,
                     GL_WRITE_ONLY, GL_RGBA8);
  glBindImageTexture(LUCENT_IMG_GBUFFER_NORMAL, r.texture(Res::gbufferNormal).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_RGBA16);
  glBindImageTexture(LUCENT_IMG_GBUFFER_EMISSIVE, r.texture(Res::gbufferEmissive).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_R11F_G11F_B10F);
  glProgramUniform1ui(program_.get(), LUCENT_LOC_VISIBILITY_BITS, visibilityLayout(frame).primitiveBits);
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
