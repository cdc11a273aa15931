#include "passes/tonemap.h"

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> ToneMapPass::programs() const { return {{"tone map", {"passes/tonemap.comp"}, {}}}; }

ToneMapPass::ToneMapPass() : program_(programs()[0]) {}

void ToneMapPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.read(Res::hdr);
  b.create(Res::ldr, texture2D("ldr", GL_RGBA8, frame.width, frame.height));
}

void ToneMapPass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  glBindTextureUnit(LUCENT_TEX_HDR, r.texture(Res::hdr).get());
  glBindSampler(LUCENT_TEX_HDR, 0);
  glBindImageTexture(LUCENT_IMG_LDR, r.texture(Res::ldr).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
  program_.use();
  glDispatchCompute((static_cast<GLuint>(frame.width) + LUCENT_TONEMAP_GROUP - 1) / LUCENT_TONEMAP_GROUP,
                    (static_cast<GLuint>(frame.height) + LUCENT_TONEMAP_GROUP - 1) / LUCENT_TONEMAP_GROUP, 1);
  glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
