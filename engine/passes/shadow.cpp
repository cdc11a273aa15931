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

namespace {

// The texels of a shadow view that the world box `moved` covers, grown by two texels (rasterization rounds, and the
// PCF taps read around a texel only what is stored), or nothing: none when the box lies outside the view, the whole
// map when a corner lies behind a perspective view's eye.
struct TexelRect {
  bool any = false;
  int x = 0, y = 0, width = 0, height = 0;
};
TexelRect movedTexels(const glm::mat4& viewProjection, const Bounds& moved, int resolution) {
  glm::vec2 lo(1e30f), hi(-1e30f);
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? moved.max.x : moved.min.x, (corner & 2) ? moved.max.y : moved.min.y,
                (corner & 4) ? moved.max.z : moved.min.z);
    glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
    if (!(clip.w > 1e-6f)) return {true, 0, 0, resolution, resolution};
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    lo = glm::min(lo, ndc), hi = glm::max(hi, ndc);
  }
  glm::ivec2 first = glm::ivec2(glm::floor((lo * 0.5f + 0.5f) * static_cast<float>(resolution))) - 2;
  glm::ivec2 last = glm::ivec2(glm::ceil((hi * 0.5f + 0.5f) * static_cast<float>(resolution))) + 2;
  first = glm::max(first, glm::ivec2(0)), last = glm::min(last, glm::ivec2(resolution));
  if (last.x <= first.x || last.y <= first.y) return {};
  return {true, first.x, first.y, last.x - first.x, last.y - first.y};
}

}  // namespace

void ShadowPass::execute(Frame& frame) {
  const ShadowViews& shadows = frame.shadows;
  const gl::Texture& maps = frame.resources.texture(Res::shadowMaps);
  glViewport(0, 0, shadows.resolution, shadows.resolution);
  // Only geometry moved (the viewer's animation, Renderer::setNodeWorld): each map is redrawn inside the texels the
  // moved boxes cover, from the chunks that reach them; the rest of it is what the same scene gives there.
  bool partial = !frame.fullRun && !frame.lightsChanged && !frame.movedGeometry.empty();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glEnable(GL_POLYGON_OFFSET_FILL);
  // Reversed depth: push stored depths away from the light (smaller values) so lit surfaces pass the test.
  glPolygonOffset(-frame.settings.shadow.slopeBias, -frame.settings.shadow.constantBias);
  for (size_t layer = 0; layer < shadows.views.size(); ++layer) {
    const glm::mat4& viewProjection = shadows.views[layer].viewProjection;
    TexelRect rect{true, 0, 0, shadows.resolution, shadows.resolution};
    if (partial) rect = movedTexels(viewProjection, frame.movedGeometry, shadows.resolution);
    if (!rect.any) continue;
    framebuffer_.attachLayer(GL_DEPTH_ATTACHMENT, maps, static_cast<int>(layer));
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.get());
    bool whole = rect.width == shadows.resolution && rect.height == shadows.resolution;
    if (!whole) {
      glEnable(GL_SCISSOR_TEST);
      glScissor(rect.x, rect.y, rect.width, rect.height);
    }
    const float clearDepth = 0.0f;
    glClearNamedFramebufferfv(framebuffer_.get(), GL_DEPTH, 0, &clearDepth);  // within the scissor
    glProgramUniform1ui(program_.get(), LUCENT_LOC_SHADOW_LAYER, static_cast<GLuint>(layer));
    if (whole) {
      frame.scene.drawAll(program_.get(), false);  // both faces cast: open meshes and single planes still shadow
    } else {
      // The chunks inside the rectangle's part of the view: the view cropped to it (x and y scaled onto [-1, 1]).
      float r = static_cast<float>(shadows.resolution);
      glm::vec2 lo = glm::vec2(rect.x, rect.y) / r * 2.0f - 1.0f;
      glm::vec2 hi = glm::vec2(rect.x + rect.width, rect.y + rect.height) / r * 2.0f - 1.0f;
      glm::mat4 crop(1.0f);
      crop[0][0] = 2.0f / (hi.x - lo.x), crop[1][1] = 2.0f / (hi.y - lo.y);
      crop[3][0] = -(hi.x + lo.x) / (hi.x - lo.x), crop[3][1] = -(hi.y + lo.y) / (hi.y - lo.y);
      CameraDraw view;
      view.viewProjection = crop * viewProjection;
      view.frontToBack = false;
      frame.scene.drawFromCamera(program_.get(), false, view);
      glDisable(GL_SCISSOR_TEST);
    }
  }
  glDisable(GL_POLYGON_OFFSET_FILL);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
