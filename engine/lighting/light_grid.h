// The light grid: per-cell light lists that forward shading (Forward+ over screen tiles, clustered forward) and
// clustered deferred shading read. A cell is a screen tile bounded in depth by its surfaces (Forward+) or a cluster:
// a tile of lights.clusterTileSize pixels times one of lights.clusterSlices exponential depth slices between the
// near plane and the far side of the scene (glsl/shared/light_grid.h). Built each frame by two passes:
//   light grid cells (light_grid_cells_pass.h): each cell's view-space bounds, and which cells can take lights;
//   light assignment (light_assign_pass.h): count, prefix sum, fill: compact lists in one pool.
// No light is ever dropped: a list that does not fit the pool is not written and its cell is shaded with every
// light (LightCullStats::counters.x counts those cells).
#pragma once

#include <vector>

#include "gl/resources.h"
#include "glsl/shared/types.h"
#include "render/settings.h"

namespace lucent {

class LightGrid {
 public:
  // Whether these settings shade from the light grid.
  static bool used(const Settings& settings);

  // Sizes the grid for this frame and binds its buffers. nearDistance/farDistance: view distances of the near plane
  // and of the farthest point of the scene; transparent: the frame draws alpha-blended surfaces; samples: of the
  // depth the cells are bounded by (MSAA).
  void prepare(const Settings& settings, int width, int height, uint32_t lightCount, float nearDistance,
               float farDistance, bool transparent, int samples);

  const gpu::LightGridUniforms& uniforms() const { return uniforms_; }
  bool clusters() const { return (uniforms_.options.y & LUCENT_GRID_CLUSTERS) != 0; }
  uint32_t cellCount() const { return uniforms_.cells.x * uniforms_.cells.y * uniforms_.cells.z; }
  int tileSize() const { return static_cast<int>(uniforms_.cells.w); }
  const gl::Buffer& statsBuffer() const { return stats_; }
  // Binned assignment's large lights: indirect dispatch (3 uints), their count, their indices.
  const gl::Buffer& largeLightBuffer() const { return largeLights_; }

  gpu::LightCullStats stats() const;          // of the last frame (waits for the GPU)
  std::vector<glm::uvec4> headers() const;    // per cell: list offset, light count, cursor, occupancy (tests)
  std::vector<uint32_t> lists() const;        // the pool (tests)
  uint32_t largeLightCount() const;           // binned: lights assigned a work group each last frame (tests)
  size_t bytes() const {
    return uniformBuffer_.bytes() + cells_.bytes() + headers_.bytes() + blocks_.bytes() + list_.bytes() +
           largeLights_.bytes();
  }
  size_t listBytes() const { return list_.bytes(); }

 private:
  gpu::LightGridUniforms uniforms_{};
  gl::Buffer uniformBuffer_, cells_, headers_, list_, stats_, blocks_, largeLights_;
};

}  // namespace lucent
