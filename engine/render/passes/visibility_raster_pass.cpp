#include "render/passes/visibility_raster_pass.h"

#include <fmt/format.h>

#include <algorithm>

#include "glsl/shared/bindings.h"

namespace lucent {

VisibilityRasterPass::VisibilityRasterPass() = default;

void VisibilityRasterPass::build(bool int64) {
  auto defines = [&](std::vector<std::string> list) {
    if (int64) list.push_back("LUCENT_RASTER_INT64");
    return list;
  };
  const std::string file = "passes/visibility_raster.comp";
  for (bool masked : {false, true}) {
    auto variant = [&](const char* stage, const char* define) {
      std::vector<std::string> list;
      if (define) list.push_back(define);
      if (masked) list.push_back("LUCENT_ALPHA_MASKED");
      return gl::Program(fmt::format("compute rasterizer: {}{}", stage, masked ? " (alpha-masked)" : ""), {file},
                         defines(list));
    };
    Stages& stages = masked ? masked_ : opaque_;
    stages.setup = variant("triangles", nullptr);
    stages.clip = variant("clipping", "LUCENT_RASTER_CLIP");
    stages.expand = variant("tile lists", "LUCENT_RASTER_EXPAND");
    stages.tiles = variant("tiles", "LUCENT_RASTER_TILES");
  }
  resolve_ = gl::Program("compute rasterizer: resolve", {file}, defines({"LUCENT_RASTER_RESOLVE"}));
  int64_ = int64;
}

void VisibilityRasterPass::execute(Frame& frame) {
  FrameTargets& targets = frame.targets;
  const GpuScene& scene = frame.scene;
  if (!resolve_ || int64_ != targets.rasterInt64) build(targets.rasterInt64);
  // Every pixel's words start at 0: reversed depth 0 is the far plane, id 0 nothing drawn.
  glClearNamedBufferData(targets.rasterPixels.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glClearNamedBufferData(targets.rasterCounters.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_PIXELS, targets.rasterPixels.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_VERTICES, scene.vertexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_INDICES, scene.indexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_COUNTERS, targets.rasterCounters.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_TRIANGLES, targets.rasterTriangles.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_TILES, targets.rasterTiles.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_CLIPPED, targets.rasterClipped.get());
  for (Stages* stages : {&opaque_, &masked_})
    for (const gl::Program* program : {&stages->setup, &stages->clip, &stages->expand, &stages->tiles}) {
      glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, targets.visibilityPrimitiveBits);
      glProgramUniform1ui(program->get(), LUCENT_LOC_RASTER_CLIP_CAPACITY, targets.rasterClipCapacity);
    }
  GLuint passes = targets.rasterInt64 ? 1 : 2;

  // Batches: all opaque draws (their setups' atomics commute, so no barrier between them), then one per
  // alpha-masked draw (its base colour texture bound for all four of its dispatches).
  const Scene& cpuScene = scene.scene();
  std::vector<std::vector<const DrawItem*>> batches(1);
  for (const DrawItem& draw : scene.draws()) {
    if (draw.indexCount < 3) continue;
    if (cpuScene.materials[static_cast<size_t>(draw.material)].alphaMode == AlphaMode::mask)
      batches.push_back({&draw});
    else
      batches[0].push_back(&draw);
  }
  // Enough work groups to fill a large GPU; a viewport of few tiles needs fewer (llvmpipe runs each in turn).
  GLuint screenTiles = static_cast<GLuint>(((targets.width + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE) *
                                           ((targets.height + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE));
  GLuint tileGroups = std::clamp(2u * screenTiles, 1u, 2048u);
  GLuint clipGroups = std::clamp(screenTiles, 1u, 64u);  // clipped triangles are few (those near the eye)
  auto slots = static_cast<GLuint>(batches.size());
  for (GLuint pass = 0; pass < passes; ++pass) {
    for (GLuint b = 0; b < slots; ++b) {
      if (batches[b].empty()) continue;
      bool masked = b > 0;
      Stages& stages = masked ? masked_ : opaque_;
      for (const gl::Program* program : {&stages.setup, &stages.clip, &stages.expand, &stages.tiles}) {
        glProgramUniform4ui(program->get(), LUCENT_LOC_RASTER_PASS, pass, pass * slots + b,
                            targets.rasterTriangleCapacity, targets.rasterTileCapacity);
        if (masked) glProgramUniform1ui(program->get(), LUCENT_LOC_DRAW_INDEX, batches[b][0]->drawIndex);
      }
      if (masked) scene.bindMaterial(batches[b][0]->material);
      stages.setup.use();
      for (const DrawItem* draw : batches[b]) {
        GLuint triangles = draw->indexCount / 3;
        glProgramUniform1ui(stages.setup.get(), LUCENT_LOC_DRAW_INDEX, draw->drawIndex);
        glProgramUniform4ui(stages.setup.get(), LUCENT_LOC_RASTER_TRIANGLES, draw->firstIndex, triangles,
                            draw->baseVertex, draw->doubleSided ? 0u : 1u);
        GLuint groups = (triangles + LUCENT_RASTER_GROUP - 1) / LUCENT_RASTER_GROUP;
        GLuint x = std::min<GLuint>(groups, 65535u);
        glDispatchCompute(x, (groups + x - 1) / x, 1);
      }
      // Each stage reads what the one before listed; the dispatches take their counts from the counters.
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      stages.clip.use();
      glDispatchCompute(clipGroups, 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      stages.expand.use();
      glDispatchCompute(tileGroups, 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
      stages.tiles.use();
      glDispatchCompute(tileGroups, 1, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // the next batch reuses the lists, the next pass reads depth
    }
  }
  glBindImageTexture(LUCENT_IMG_RASTER_DEPTH, targets.depth.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(LUCENT_IMG_RASTER_VISIBILITY, targets.visibility.get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  resolve_.use();
  glDispatchCompute(static_cast<GLuint>((targets.width + 15) / 16), static_cast<GLuint>((targets.height + 15) / 16), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
