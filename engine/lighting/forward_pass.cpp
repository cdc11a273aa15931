#include "lighting/forward_pass.h"

#include <algorithm>

#include "glsl/shared/bindings.h"

namespace lucent {

void ForwardPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  bool grid = frame.grid != nullptr;
  bool gi = frame.voxels && frame.uniforms.indirect.x > 0.0f;
  bool thinWalls = gi && frame.voxels->wallFlags;  // voxel.thinWalls: cones keep to their side of thin walls
  auto key = std::make_tuple(grid, gi, thinWalls);
  auto it = programs_.find(key);
  if (it == programs_.end()) {
    std::vector<std::string> defines = {"LUCENT_FORWARD"};
    if (grid) defines.push_back("LUCENT_LIGHT_GRID");
    if (gi) defines.push_back("LUCENT_FORWARD_GI");
    if (thinWalls) defines.push_back("LUCENT_THIN_WALLS");
    it = programs_
             .emplace(key, gl::Program(std::string("forward shading") + (grid ? " light grid" : " every light") +
                                           (gi ? " gi" : "") + (thinWalls ? " thin walls" : ""),
                                       {"passes/gbuffer.vert", "passes/forward.frag"}, defines))
             .first;
  }
  GLuint program = it->second.get();
  if (gi) {
    bindVoxelTextures(*frame.voxels);
    glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, targets.coneFragmentDepth.get());  // which surface had its cones traced
    glBindSampler(LUCENT_TEX_GBUFFER_DEPTH, 0);
  }

  GLuint framebuffer = targets.forwardFramebuffer.get();
  bool final = frame.settings.render.debugView == DebugView::final;
  glm::vec4 clear = final ? glm::vec4(frame.settings.render.background, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, &clear.x);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, targets.width, targets.height);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glFrontFace(GL_CCW);
  const Scene& scene = frame.scene.scene();
  auto blended = [&](const DrawItem& d) {
    return scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend;
  };
  // 1. Opaque and masked: exactly the pre-pass's visible fragments. With GI they read the indirect light the cone
  //    passes traced over the same surfaces (cone_gbuffer_pass.h).
  if (gi) glProgramUniform1i(program, LUCENT_LOC_FORWARD_TRACED, 1);
  glDepthFunc(GL_EQUAL);
  frame.scene.drawFromCamera(program, true, cameraDraw(frame), blended);
  if (gi) glProgramUniform1i(program, LUCENT_LOC_FORWARD_TRACED, 0);  // blended: per fragment
  // 2. Blended, farthest first (sorted by the view distance of their bounds' centres; intersecting or nested
  //    transparent surfaces can still come out in the wrong order: the usual limit of sorting per draw).
  std::vector<const DrawItem*> transparent;
  for (const DrawItem& d : frame.scene.draws())
    if (blended(d)) transparent.push_back(&d);
  if (!transparent.empty()) {
    glm::mat4 view = frame.uniforms.view;
    auto distance = [&](const DrawItem* d) { return -(view * glm::vec4(d->worldBounds.center(), 1.0f)).z; };
    std::stable_sort(transparent.begin(), transparent.end(),
                     [&](const DrawItem* a, const DrawItem* b) { return distance(a) > distance(b); });
    glDepthFunc(GL_GREATER);  // reversed depth
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied
    frame.scene.drawItems(program, true, transparent);
    glDisable(GL_BLEND);
  }
  glDepthMask(GL_TRUE);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (targets.msaaColor) {
    glBlitNamedFramebuffer(framebuffer, targets.resolveFramebuffer.get(), 0, 0, targets.width, targets.height, 0, 0,
                           targets.width, targets.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
}

}  // namespace lucent
