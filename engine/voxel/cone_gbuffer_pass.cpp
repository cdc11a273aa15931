#include "voxel/cone_gbuffer_pass.h"

namespace lucent {

ConeGBufferPass::ConeGBufferPass()
    : program_("cone g-buffer", {"passes/gbuffer.vert", "passes/gbuffer.frag"}, {"LUCENT_CONE_GBUFFER"}) {}

void ConeGBufferPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  GLuint framebuffer = targets.coneFramebuffer.get();
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  const float clearNormal[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, 1, clearNormal);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, 3, clearNormal);  // fragment depth: 0, the far plane
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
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
