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
  program_.use();
  glBindVertexArray(frame.scene.vertexArray());
  int boundMaterial = -1;
  for (const DrawItem& draw : frame.scene.draws()) {
    if (draw.material != boundMaterial) frame.scene.bindMaterial(boundMaterial = draw.material);
    if (draw.doubleSided)
      glDisable(GL_CULL_FACE);
    else
      glEnable(GL_CULL_FACE);
    glProgramUniform1ui(program_.get(), LUCENT_LOC_DRAW_INDEX, draw.drawIndex);
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(draw.indexCount), GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(static_cast<uintptr_t>(draw.firstIndex) * 4),
                             static_cast<GLint>(draw.baseVertex));
  }
  glDisable(GL_CULL_FACE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace lucent
