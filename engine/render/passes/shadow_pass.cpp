#include "render/passes/shadow_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

ShadowPass::ShadowPass() : program_("shadow", {"passes/shadow.vert", "passes/shadow.frag"}) {}

bool ShadowPass::shouldRun(const Frame& frame) const {
  return frame.settings.shadow.enabled && !frame.shadows.views.empty() &&
         (!frame.shadows.valid || frame.settings.shadow.updateEveryFrame);
}

void ShadowPass::execute(Frame& frame) {
  ShadowMaps& shadows = frame.shadows;
  glViewport(0, 0, shadows.resolution, shadows.resolution);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  // Reversed depth: push stored depths away from the light (smaller values) so lit surfaces pass the test.
  glPolygonOffset(-frame.settings.shadow.slopeBias, -frame.settings.shadow.constantBias);
  for (size_t layer = 0; layer < shadows.views.size(); ++layer) {
    shadows.framebuffer.attachLayer(GL_DEPTH_ATTACHMENT, shadows.depth, static_cast<int>(layer));
    glBindFramebuffer(GL_FRAMEBUFFER, shadows.framebuffer.get());
    const float clearDepth = 0.0f;
    glClearNamedFramebufferfv(shadows.framebuffer.get(), GL_DEPTH, 0, &clearDepth);
    glProgramUniform1ui(program_.get(), LUCENT_LOC_SHADOW_LAYER, static_cast<GLuint>(layer));
    frame.scene.drawAll(program_.get(), false);  // both faces cast: open meshes and single planes still shadow
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  shadows.valid = true;
  if (frame.voxels) frame.voxels->lightingValid = false;  // new shadows: re-inject radiance
}

}  // namespace lucent
