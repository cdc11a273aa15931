#include "passes/visibility_raster.h"

#include <fmt/format.h>

#include <algorithm>

#include <optional>

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "passes/visibility.h"
#include "platform/gl_info.h"
#include "render/frame_graph.h"

namespace lucent {

namespace {

gl::ProgramDesc stageProgram(const char* stage, std::optional<variant::Flag> define, bool masked, bool int64) {
  std::vector<gl::Define> defines;
  if (define) defines.emplace_back(*define);
  if (masked) defines.emplace_back(variant::alphaMasked);
  if (int64) defines.emplace_back(variant::rasterInt64);
  return {fmt::format("compute rasterizer: {}{}", stage, masked ? " (alpha-masked)" : ""),
          {"passes/visibility_raster.comp"},
          defines};
}

gl::ProgramDesc resolveProgram(bool int64) {
  std::vector<gl::Define> defines = {variant::rasterResolve};
  if (int64) defines.emplace_back(variant::rasterInt64);
  return {"compute rasterizer: resolve", {"passes/visibility_raster.comp"}, defines};
}

// Triangles and tiles the lists hold (the class comment says why these sizes).
struct RasterCapacity {
  size_t batches = 1, sceneTriangles = 0;
  uint32_t tiles = 0, triangles = 0, clipped = 0;
};

RasterCapacity rasterCapacity(const Frame& frame) {
  RasterCapacity c;
  for (const DrawItem& draw : frame.scene.draws()) {
    c.batches += frame.scene.scene().materials[static_cast<size_t>(draw.material)].alphaMode == AlphaMode::mask;
    c.sceneTriangles += draw.indexCount / 3;
  }
  auto screenTiles = static_cast<size_t>((frame.width + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE) *
                     static_cast<size_t>((frame.height + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE);
  c.tiles = static_cast<uint32_t>(std::max<size_t>(64 * screenTiles, 4096));
  c.triangles = c.tiles / 2;
  c.clipped = static_cast<uint32_t>(std::max<size_t>(c.sceneTriangles, 1));
  return c;
}

}  // namespace

std::vector<gl::ProgramDesc> VisibilityRasterPass::programs() const {
  std::vector<gl::ProgramDesc> out;
  bool int64Available = hasExtension("GL_NV_shader_atomic_int64") && hasExtension("GL_ARB_gpu_shader_int64");
  for (bool int64 : {false, true}) {
    if (int64 && !int64Available) continue;  // the variant needs the extension to compile
    for (bool masked : {false, true}) {
      out.push_back(stageProgram("triangles", std::nullopt, masked, int64));
      out.push_back(stageProgram("clipping", variant::rasterClip, masked, int64));
      out.push_back(stageProgram("tile lists", variant::rasterExpand, masked, int64));
      out.push_back(stageProgram("tiles", variant::rasterTiles, masked, int64));
    }
    out.push_back(resolveProgram(int64));
  }
  return out;
}

VisibilityRasterPass::VisibilityRasterPass() = default;

void VisibilityRasterPass::build(bool int64) {
  for (bool masked : {false, true}) {
    Stages& stages = masked ? masked_ : opaque_;
    stages.setup = gl::Program(stageProgram("triangles", std::nullopt, masked, int64));
    stages.clip = gl::Program(stageProgram("clipping", variant::rasterClip, masked, int64));
    stages.expand = gl::Program(stageProgram("tile lists", variant::rasterExpand, masked, int64));
    stages.tiles = gl::Program(stageProgram("tiles", variant::rasterTiles, masked, int64));
  }
  resolve_ = gl::Program(resolveProgram(int64));
  int64_ = int64;
}

bool VisibilityRasterPass::enabled(const Frame& frame) const { return visibilityLayout(frame).computeRaster; }

void VisibilityRasterPass::declare(PassBuilder& b, const Frame& frame) const {
  RasterCapacity c = rasterCapacity(frame);
  b.read(Res::camera);
  b.create(Res::visibility, visibilityDesc(frame));
  b.create(Res::depth, depthDesc(frame));
  b.create(Res::rasterCounters, buffer("compute rasterizer counters", 2 * c.batches * sizeof(gpu::RasterCounters)));
  b.create(Res::rasterTriangles, buffer("compute rasterizer triangles", c.triangles * sizeof(gpu::RasterTriangle)));
  b.create(Res::rasterTiles, buffer("compute rasterizer tiles", c.tiles * 2 * sizeof(uint32_t)));
  b.create(Res::rasterClipped, buffer("compute rasterizer clip list", c.clipped * 16));
  b.create(Res::rasterPixels, buffer("compute rasterizer pixels",
                                     static_cast<size_t>(frame.width) * static_cast<size_t>(frame.height) * 8));
}

void VisibilityRasterPass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  const GpuScene& scene = frame.scene;
  VisibilityLayout layout = visibilityLayout(frame);
  RasterCapacity capacity = rasterCapacity(frame);
  if (!resolve_ || int64_ != layout.rasterInt64) build(layout.rasterInt64);
  // Every pixel's words start at 0: reversed depth 0 is the far plane, id 0 nothing drawn.
  glClearNamedBufferData(r.buffer(Res::rasterPixels).get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glClearNamedBufferData(r.buffer(Res::rasterCounters).get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_PIXELS, r.buffer(Res::rasterPixels).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_VERTICES, scene.vertexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_INDICES, scene.indexBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_COUNTERS, r.buffer(Res::rasterCounters).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_TRIANGLES, r.buffer(Res::rasterTriangles).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_TILES, r.buffer(Res::rasterTiles).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_RASTER_CLIPPED, r.buffer(Res::rasterClipped).get());
  for (Stages* stages : {&opaque_, &masked_})
    for (const gl::Program* program : {&stages->setup, &stages->clip, &stages->expand, &stages->tiles}) {
      glProgramUniform1ui(program->get(), LUCENT_LOC_VISIBILITY_BITS, layout.primitiveBits);
      glProgramUniform1ui(program->get(), LUCENT_LOC_RASTER_CLIP_CAPACITY, capacity.clipped);
    }
  GLuint passes = layout.rasterInt64 ? 1 : 2;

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
  GLuint screenTiles = static_cast<GLuint>(((frame.width + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE) *
                                           ((frame.height + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE));
  GLuint tileGroups = std::clamp(2u * screenTiles, 1u, 2048u);
  GLuint clipGroups = std::clamp(screenTiles, 1u, 64u);  // clipped triangles are few (those near the eye)
  auto slots = static_cast<GLuint>(batches.size());
  for (GLuint pass = 0; pass < passes; ++pass) {
    for (GLuint b = 0; b < slots; ++b) {
      if (batches[b].empty()) continue;
      bool masked = b > 0;
      Stages& stages = masked ? masked_ : opaque_;
      for (const gl::Program* program : {&stages.setup, &stages.clip, &stages.expand, &stages.tiles}) {
        glProgramUniform4ui(program->get(), LUCENT_LOC_RASTER_PASS, pass, pass * slots + b, capacity.triangles,
                            capacity.tiles);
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
  glBindImageTexture(LUCENT_IMG_RASTER_DEPTH, r.texture(Res::depth).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
  glBindImageTexture(LUCENT_IMG_RASTER_VISIBILITY, r.texture(Res::visibility).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY,
                     GL_R32UI);
  resolve_.use();
  glDispatchCompute(static_cast<GLuint>((frame.width + 15) / 16), static_cast<GLuint>((frame.height + 15) / 16), 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

}  // namespace lucent
