#include "passes/shadow.h"

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "render/lights.h"

namespace lucent {

std::vector<gl::ProgramDesc> ShadowPass::programs() const {
  return {{"shadow", {"passes/shadow.vert", "passes/shadow.frag"}, {}}};
}

ShadowPass::ShadowPass() : program_(programs()[0]), framebuffer_("shadow maps") { framebuffer_.setDrawBuffers(0); }

bool ShadowPass::enabled(const Frame& frame) const { return hasShadowMaps(frame); }

void ShadowPass::declare(PassBuilder& b, const Frame& frame) const {
  const ShadowViews& s = frame.shadows;
  b.create(Res::shadowMaps,
           textureArray(fmt::format("shadow maps {}x{}x{}", s.resolution, s.resolution, s.views.size()),
                        GL_DEPTH_COMPONENT32F, s.resolution, s.resolution, static_cast<int>(s.views.size())));
  b.read(Res::lights);
  b.read(Res::geometry);
  b.setting(frame.settings.shadow.slopeBias);
  b.setting(frame.settings.shadow.constantBias);
  if (frame.settings.shadow.updateEveryFrame) b.everyFrame();
}

void ShadowPass::execute(Frame& frame) {
  const ShadowViews& shadows = frame.shadows;
  const gl::Texture& maps = frame.resources.texture(Res::shadowMaps);
  glViewport(0, 0, shadows.resolution, shadows.resolution);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  // Reversed depth: push stored depths away from the light (smaller values) so lit surfaces pass the test.
  glPolygonOffset(-frame.settings.shadow.slopeBias, -frame.settings.shadow.constantBias);
  for (size_t layer = 0; layer < shadows.views.size(); ++layer) {
    framebuffer_.attachLayer(GL_DEPTH_ATTACHMENT, maps, static_cast<int>(layer));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    const float clearDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer_.get(), GL_DEPTH, 0, &clearDepth);
    glProgramUniform1ui(program_.get(), LUCENT_LOC_SHADOW_LAYER, static_cast<GLuint>(layer));
    frame.scene.drawAll(program_.get(), false);  // both faces cast: open meshes and single planes still shadow
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
