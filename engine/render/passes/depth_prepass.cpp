#include "render/passes/depth_prepass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

DepthPrepass::DepthPrepass()
    : program_("depth pre-pass", {"passes/depth_prepass.vert", "passes/depth_prepass.frag"}),
      masked_("depth pre-pass, alpha-masked", {"passes/depth_prepass.vert", "passes/depth_prepass.frag"},
              {"LUCENT_ALPHA_MASKED"}) {}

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
  // Opaque draws first (nearest first, depth tested early), then the alpha-masked ones against their depth.
  auto alphaMode = [&](const DrawItem& d) { return scene.materials[static_cast<size_t>(d.material)].alphaMode; };
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame), [&](const DrawItem& d) {
    return alphaMode(d) == AlphaMode::mask || (forward && alphaMode(d) == AlphaMode::blend);
  });
  frame.scene.drawFromCamera(masked_.get(), true, cameraDraw(frame),
                             [&](const DrawItem& d) { return alphaMode(d) != AlphaMode::mask; });
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
