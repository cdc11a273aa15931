#include "passes/light_grid_cells.h"

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/frame_graph.h"
#include "render/light_grid.h"

namespace lucent {
namespace {

// Tiles and occupancy read the depth per sample and work in tiles; clusters need neither (tileSize 0).
gl::ProgramDesc cellProgram(const std::string& file, int tileSize, int samples) {
  std::vector<gl::Define> defines;
  if (tileSize > 0) defines = {{variant::tileSize, tileSize}, {variant::msaaSamples, samples}};
  return {fmt::format("{} {}px {}x", file, tileSize, samples), {"passes/" + file}, defines};
}

}  // namespace

std::vector<gl::ProgramDesc> LightGridCellsPass::programs() const {
  std::vector<gl::ProgramDesc> out;
  for (int samples : {1, 2, 4, 8}) {
    for (int tile : {8, 16, 32}) out.push_back(cellProgram("light_grid_tiles.comp", tile, samples));
    out.push_back(cellProgram("light_grid_occupancy.comp", 8, samples));
  }
  out.push_back(cellProgram("light_grid_clusters.comp", 0, 1));
  return out;
}

const gl::Program& LightGridCellsPass::program(const std::string& file, int tileSize, int samples) {
  auto key = std::make_tuple(file, tileSize, samples);
  auto it = programs_.find(key);
  if (it == programs_.end()) it = programs_.emplace(key, gl::Program(cellProgram(file, tileSize, samples))).first;
  return it->second;
}

void LightGridCellsPass::declare(PassBuilder& b, const Frame& frame) const {
  glm::uvec4 cells = LightGrid::cells(frame.settings, frame.width, frame.height);
  size_t cellCount = static_cast<size_t>(cells.x) * cells.y * cells.z;
  uint64_t pool = LightGrid::pool(frame.settings, cellCount, frame.lightCount);
  b.read(Res::camera);
  b.read(sceneDepth(frame));
  // What sizes the buffers below (and what a size past the driver's limits names).
  const LightSettings& l = frame.settings.lights;
  for (const int* field : {&l.tileSize, &l.clusterTileSize, &l.clusterSlices, &l.listCapacity}) b.setting(*field);
  b.create(Res::gridCells, buffer("light grid cells", cellCount * sizeof(gpu::LightGridCell)));
  b.create(Res::gridHeaders, buffer("light grid headers", cellCount * sizeof(glm::uvec4)));
  b.create(Res::gridBlocks, buffer("light grid scan blocks", 2 * ((cellCount + 1023) / 1024) * sizeof(uint32_t)));
  b.create(Res::gridList, buffer("light grid lists (pool)", pool * sizeof(uint32_t)));
  b.create(Res::gridStats, buffer("light grid stats", sizeof(gpu::LightCullStats)));
  if (frame.settings.lights.assignment == LightAssignment::binned)
    b.create(Res::gridLargeLights,
             buffer("light grid large lights",
                    (4 + static_cast<size_t>(std::max(frame.lightCount, 1u))) * sizeof(uint32_t)));
}

void LightGridCellsPass::execute(Frame& frame) {
  // The depth slices span the near plane to the farthest corner of any draw's current bounds.
  glm::mat4 projection = frame.uniforms.projection, view = frame.uniforms.view;
  glm::vec4 nearPoint = glm::inverse(projection) * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
  float nearDistance = -nearPoint.z / nearPoint.w, farDistance = 0.0f;
  bool transparent = false;
  for (const DrawItem& d : frame.scene.draws()) {
    for (int corner = 0; corner < 8; ++corner) {
      glm::vec3 p((corner & 1) ? d.worldBounds.max.x : d.worldBounds.min.x,
                  (corner & 2) ? d.worldBounds.max.y : d.worldBounds.min.y,
                  (corner & 4) ? d.worldBounds.max.z : d.worldBounds.min.z);
      farDistance = std::max(farDistance, -(view * glm::vec4(p, 1.0f)).z);
    }
    transparent =
        transparent || (frame.settings.render.shading == ShadingPath::forward &&
                        frame.scene.scene().materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend);
  }
  LightGrid& grid = *frame.grid;
  grid.prepare(frame, nearDistance, farDistance, transparent, forwardSamples(frame));
  const gpu::LightGridUniforms& u = grid.uniforms();
  int samples = static_cast<int>(u.options.w);
  glBindTextureUnit(LUCENT_TEX_SCENE_DEPTH, frame.resources.texture(sceneDepth(frame)).get());
  glBindSampler(LUCENT_TEX_SCENE_DEPTH, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  if (!grid.clusters()) {
    program("light_grid_tiles.comp", grid.tileSize(), samples).use();
    glDispatchCompute(u.cells.x, u.cells.y, 1);
  } else {
    if (u.options.y & LUCENT_GRID_OCCUPANCY) {
      program("light_grid_occupancy.comp", 8, samples).use();
      glDispatchCompute((static_cast<GLuint>(frame.width) + 7) / 8, (static_cast<GLuint>(frame.height) + 7) / 8, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    program("light_grid_clusters.comp", 0, 1).use();
    glDispatchCompute((grid.cellCount() + LUCENT_GRID_GROUP - 1) / LUCENT_GRID_GROUP, 1, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

}  // namespace lucent
