#include "passes/visibility.h"

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/frame_graph.h"

namespace lucent {

ResourceDesc visibilityDesc(const Frame& frame) {
  GLenum format = visibilityLayout(frame).primitiveBits > 0 ? GL_R32UI : GL_RG32UI;
  return texture2D("visibility (draw, triangle)", format, frame.width, frame.height);
}

std::vector<gl::ProgramDesc> VisibilityPass::programs() const {
  return {{"visibility buffer", {"passes/depth_prepass.vert", "passes/visibility.frag"}, {}},
          {"visibility buffer, alpha-masked",
           {"passes/depth_prepass.vert", "passes/visibility.frag"},
           {variant::alphaMasked}}};
}

VisibilityPass::VisibilityPass() : program_(programs()[0]), masked_(programs()[1]) {}

bool VisibilityPass::enabled(const Frame& frame) const {
  return usesVisibilityGBuffer(frame.settings) && !visibilityLayout(frame).computeRaster;
}

void VisibilityPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.create(Res::visibility, visibilityDesc(frame));
  b.create(Res::depth, depthDesc(frame));
}

void VisibilityPass::execute(Frame& frame) {
  GLuint framebuffer = frame.resources.framebuffer(
      {{GL_COLOR_ATTACHMENT0 + LUCENT_OUT_COLOR, Res::visibility}, {GL_DEPTH_ATTACHMENT, Res::depth}});
  const float clearDepth = 0.0f;  // reversed depth: 0 is the far plane; the visibility target needs no clear
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, frame.width, frame.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glFrontFace(GL_CCW);
  // Opaque draws first (nearest first, depth tested early), then the alpha-masked ones against their depth.
  const Scene& scene = frame.scene.scene();
  auto masked = [&](const DrawItem& d) {
    return scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::mask;
  };
  unsigned bits = visibilityLayout(frame).primitiveBits;
  for (const gl::Program* program : {&program_, &masked_})
    glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, bits);
  frame.scene.drawFromCamera(program_.get(), true, cameraDraw(frame, LUCENT_LOC_TRIANGLE_OFFSET), masked);
  frame.scene.drawFromCamera(masked_.get(), true, cameraDraw(frame, LUCENT_LOC_TRIANGLE_OFFSET),
                             [&](const DrawItem& d) { return !masked(d); });
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
