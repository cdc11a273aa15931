#include "render/passes/gbuffer_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

GBufferPass::GBufferPass() : program_("g-buffer", {"passes/gbuffer.vert", "passes/gbuffer.frag"}) {}

void GBufferPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  GLuint framebuffer = targets.gbufferFramebuffer.get();
  const float zero[4] = {0, 0, 0, 0};
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  for (int i = 0; i < 3; ++i) glClearNamedFramebufferfv(framebuffer, GL_COLOR, i, zero);
  bool prepass = frame.settings.render.depthPrepass;  // depth is already there: shade only the visible fragment
  if (!prepass) glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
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
