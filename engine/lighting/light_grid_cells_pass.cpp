#include "lighting/light_grid_cells_pass.h"

#include <fmt/format.h>

#include "glsl/shared/bindings.h"
#include "lighting/light_grid.h"

namespace lucent {

const gl::Program& LightGridCellsPass::program(const std::string& file, int tileSize, int samples) {
  auto key = std::make_tuple(file, tileSize, samples);
  auto it = programs_.find(key);
  if (it == programs_.end())
    it = programs_
             .emplace(key, gl::Program(fmt::format("{} {}px {}x", file, tileSize, samples), {"passes/" + file},
                                       {fmt::format("LUCENT_TILE_SIZE {}", tileSize),
                                        fmt::format("LUCENT_MSAA_SAMPLES {}", samples)}))
             .first;
  return it->second;
}

void LightGridCellsPass::execute(Frame& frame) {
  LightGrid& grid = *frame.grid;
  const gpu::LightGridUniforms& u = grid.uniforms();
  int samples = static_cast<int>(u.options.w);
  glBindTextureUnit(LUCENT_TEX_SCENE_DEPTH, frame.targets.sceneDepth().get());
  glBindSampler(LUCENT_TEX_SCENE_DEPTH, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  if (!grid.clusters()) {
    program("light_grid_tiles.comp", grid.tileSize(), samples).use();
    glDispatchCompute(u.cells.x, u.cells.y, 1);
  } else {
    if (u.options.y & LUCENT_GRID_OCCUPANCY) {
      program("light_grid_occupancy.comp", 8, samples).use();
      glDispatchCompute((static_cast<GLuint>(frame.targets.width) + 7) / 8,
                        (static_cast<GLuint>(frame.targets.height) + 7) / 8, 1);
      glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    }
    program("light_grid_clusters.comp", 0, 1).use();
    glDispatchCompute((grid.cellCount() + LUCENT_GRID_GROUP - 1) / LUCENT_GRID_GROUP, 1, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

}  // namespace lucent
