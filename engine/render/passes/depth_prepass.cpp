#include "render/passes/depth_prepass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

DepthPrepass::DepthPrepass() : program_("depth pre-pass", {"passes/depth_prepass.vert", "passes/depth_prepass.frag"}) {}

void DepthPrepass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  bool forward = frame.settings.render.shading == ShadingPath::forward;
  GLuint framebuffer = forward ? targets.forwardFramebuffer.get() : targets.gbufferFramebuffer.get();
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  const Scene& scene = frame.scene.scene();
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame), [&](const DrawItem& d) {
    return forward && scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend;
  });
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
