#include "render/passes/depth_prepass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

DepthPrepass::DepthPrepass() : program_("depth pre-pass", {"passes/depth_prepass.vert", "passes/depth_prepass.frag"}) {}

void DepthPrepass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  GLuint framebuffer = targets.gbufferFramebuffer.get();
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  frame.scene.drawAll(program_.get(), true);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
