#include "passes/depth_prepass.h"

#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

std::vector<gl::ProgramDesc> DepthPrepass::programs() const {
  return {{"depth pre-pass", {"passes/depth_prepass.vert", "passes/depth_prepass.frag"}, {}},
          {"depth pre-pass, alpha-masked",
           {"passes/depth_prepass.vert", "passes/depth_prepass.frag"},
           {variant::alphaMasked}}};
}

DepthPrepass::DepthPrepass() : program_(programs()[0]), masked_(programs()[1]) {}

bool DepthPrepass::enabled(const Frame& frame) const {
  const RenderSettings& r = frame.settings.render;
  return r.shading == ShadingPath::forward || (r.depthPrepass && r.gbuffer == GBufferPath::raster);
}

void DepthPrepass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  if (forwardMsaa(frame))
    b.create(Res::forwardDepth, forwardDepthDesc(frame));
  else
    b.create(Res::depth, depthDesc(frame));
}

void DepthPrepass::execute(Frame& frame) {
  bool forward = frame.settings.render.shading == ShadingPath::forward;
  GLuint framebuffer = frame.resources.framebuffer({{GL_DEPTH_ATTACHMENT, sceneDepth(frame)}});
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, frame.width, frame.height);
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
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
