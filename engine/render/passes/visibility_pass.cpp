#include "render/passes/visibility_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

VisibilityPass::VisibilityPass()
    : program_("visibility buffer", {"passes/depth_prepass.vert", "passes/visibility.frag"}),
      masked_("visibility buffer, alpha-masked", {"passes/depth_prepass.vert", "passes/visibility.frag"},
              {"LUCENT_ALPHA_MASKED"}) {}

void VisibilityPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  GLuint framebuffer = targets.visibilityFramebuffer.get();
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane; the visibility target needs no clear
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  // Opaque draws first (nearest first, depth tested early), then the alpha-masked ones against their depth.
  const Scene& scene = frame.scene.scene();
  auto masked = [&](const DrawItem& d) {
    return scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::mask;
  };
  for (const gl::Program* program : {&program_, &masked_})
    glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, targets.visibilityPrimitiveBits);
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame, LUCENT_LOC_TRIANGLE_OFFSET), masked);
  frame.scene.drawFromCamera(masked_.get(), true, cameraDraw(frame, LUCENT_LOC_TRIANGLE_OFFSET),
                             [&](const DrawItem& d) { return !masked(d); });
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
