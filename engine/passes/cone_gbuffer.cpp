#include "passes/cone_gbuffer.h"

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> ConeGBufferPass::programs() const {
  return {{"cone g-buffer", {"passes/gbuffer.vert", "passes/gbuffer.frag"}, {variant::coneGBuffer}}};
}

ConeGBufferPass::ConeGBufferPass() : program_(programs()[0]) {}

void ConeGBufferPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.create(Res::coneNormal, texture2D("cone g-buffer normal", GL_RGBA16, frame.width, frame.height));
  b.create(Res::coneDepth, texture2D("cone g-buffer depth", GL_DEPTH_COMPONENT32F, frame.width, frame.height));
  b.create(Res::coneFragmentDepth, texture2D("cone g-buffer fragment depth", GL_R32F, frame.width, frame.height));
}

void ConeGBufferPass::execute(Frame& frame) {
  GLuint framebuffer =
      frame.resources.framebuffer({{GL_COLOR_ATTACHMENT0 + LUCENT_OUT_GBUFFER_NORMAL, Res::coneNormal},
                                   {GL_COLOR_ATTACHMENT0 + LUCENT_OUT_FRAGMENT_DEPTH, Res::coneFragmentDepth},
                                   {GL_DEPTH_ATTACHMENT, Res::coneDepth}});
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  const float clearNormal[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, LUCENT_OUT_GBUFFER_NORMAL, clearNormal);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, LUCENT_OUT_FRAGMENT_DEPTH, clearNormal);  // 0: the far plane
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, frame.width, frame.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  const Scene& scene = frame.scene.scene();
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame), [&](const DrawItem& d) {
    return scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend;
  });
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

}  // namespace lucent
