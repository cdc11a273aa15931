#include "passes/forward.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "passes/cone_trace.h"
#include "passes/targets.h"
#include "render/frame_graph.h"
#include "render/lights.h"
#include "voxel/voxel_volume.h"

namespace lucent {

namespace {

gl::ProgramDesc forwardProgram(bool grid, bool gi, bool thinWalls, bool bricks) {
  std::vector<gl::Define> defines = {variant::forward};
  if (grid) defines.emplace_back(variant::lightGrid);
  if (gi) defines.emplace_back(variant::forwardGi);
  if (thinWalls) defines.emplace_back(variant::thinWalls);
  if (bricks) defines.emplace_back(variant::directionalBricks);
  return {std::string("forward shading") + (grid ? " light grid" : " every light") + (gi ? " gi" : "") +
              (thinWalls ? " thin walls" : "") + (bricks ? " bricks" : ""),
          {"passes/gbuffer.vert", "passes/forward.frag"},
          defines};
}

gl::ProgramDesc backgroundProgram() {
  return {"forward background", {"passes/forward_background.vert", "passes/forward_background.frag"}, {}};
}

}  // namespace

std::vector<gl::ProgramDesc> ForwardPass::programs() const {
  std::vector<gl::ProgramDesc> out = {backgroundProgram()};
  for (bool grid : {false, true})
    for (bool gi : {false, true})
      for (bool thinWalls : {false, true})
        for (bool bricks : {false, true})
          if (gi || (!thinWalls && !bricks))  // thin walls and bricks shape cones only
            out.push_back(forwardProgram(grid, gi, thinWalls, bricks));
  return out;
}

void ForwardPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.read(Res::lights);
  b.read(sceneDepth(frame));
  if (hasShadowMaps(frame)) b.read(Res::shadowMaps);
  if (frame.grid) b.read(Res::gridList);
  if (tracesCones(frame)) {
    // Opaque surfaces read what the cone passes traced over the cone g-buffer; blended ones trace their own.
    for (Res r : {Res::indirectDiffuse, Res::indirectSpecular, Res::coneFragmentDepth}) b.read(r);
    readVoxelVolumes(b, frame);
  }
  b.create(Res::hdr, hdrDesc(frame));
  if (forwardMsaa(frame)) b.create(Res::forwardColor, forwardColorDesc(frame));
}

void ForwardPass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  bool grid = frame.grid != nullptr;
  bool gi = tracesCones(frame);
  bool thinWalls = gi && frame.settings.voxel.thinWalls;  // cones keep to their side of thin walls
  bool bricks = gi && frame.voxels->storage == LUCENT_STORAGE_BRICKS;
  auto key = std::make_tuple(grid, gi, thinWalls, bricks);
  auto it = programs_.find(key);
  if (it == programs_.end())
    it = programs_.emplace(key, gl::Program(forwardProgram(grid, gi, thinWalls, bricks))).first;
  GLuint program = it->second.get();
  bindShadowMaps(frame);
  bindIndirectLight(frame);
  if (gi) {
    bindVoxelTextures(frame);
    // Which surface had its cones traced.
    glBindTextureUnit(LUCENT_TEX_GBUFFER_DEPTH, r.texture(Res::coneFragmentDepth).get());
    glBindSampler(LUCENT_TEX_GBUFFER_DEPTH, 0);
  }

  GLuint framebuffer = frame.resources.framebuffer(forwardAttachments(frame));
  bool final = frame.settings.render.debugView == DebugView::final;
  glm::vec4 clear = final ? glm::vec4(frame.settings.render.background, 1.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
  glClearNamedFramebufferfv(framebuffer, GL_COLOR, 0, &clear.x);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, frame.width, frame.height);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glFrontFace(GL_CCW);
  const Scene& scene = frame.scene.scene();
  // 0. An environment map behind everything: where the pre-pass left the cleared (far) depth.
  if (final && scene.environment.present()) {
    if (!background_) background_ = gl::Program(backgroundProgram());
    frame.scene.bindEnvironment();
    glUseProgram(background_.get());
    glBindVertexArray(frame.scene.vertexArray());
    glDepthFunc(GL_EQUAL);
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  auto blended = [&](const DrawItem& d) {
    return scene.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend;
  };
  // 1. Opaque and masked: exactly the pre-pass's visible fragments. With GI they read the indirect light the cone
  //    passes traced over the same surfaces (cone_gbuffer.h).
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
  if (forwardMsaa(frame)) {
    GLuint resolve = frame.resources.framebuffer({{GL_COLOR_ATTACHMENT0, Res::hdr}});
    glBlitNamedFramebuffer(framebuffer, resolve, 0, 0, frame.width, frame.height, 0, 0, frame.width, frame.height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
}

}  // namespace lucent
