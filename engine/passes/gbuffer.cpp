#include "passes/gbuffer.h"

#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> GBufferPass::programs() const {
  return {{"g-buffer", {"passes/gbuffer.vert", "passes/gbuffer.frag"}, {}}};
}

GBufferPass::GBufferPass() : program_(programs()[0]) {}

void GBufferPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  for (Res r : {Res::gbufferAlbedo, Res::gbufferNormal, Res::gbufferEmissive}) b.create(r, gbufferDesc(frame, r));
  if (frame.settings.render.depthPrepass)
    b.read(Res::depth);
  else
    b.create(Res::depth, depthDesc(frame));
  b.setting(frame.settings.render.depthPrepass);
}

void GBufferPass::execute(Frame& frame) {
  GLuint framebuffer = frame.resources.framebuffer(gbufferAttachments());
  const float zero[4] = {0, 0, 0, 0};
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  for (int i = 0; i < 3; ++i) glClearNamedFramebufferfv(framebuffer, GL_COLOR, i, zero);
  bool prepass = frame.settings.render.depthPrepass;  // depth is already there: shade only the visible fragment
  if (!prepass) glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, frame.width, frame.height);
  glEnable(GL_FRAMEBUFFER_SRGB);  // encode albedo into its sRGB attachment
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(prepass ? GL_EQUAL : GL_GREATER);
  glDepthMask(prepass ? GL_FALSE : GL_TRUE);
  glFrontFace(GL_CCW);
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame));
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDepthMask(GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
