// The light grid: per-cell light lists that forward shading (Forward+ over screen tiles, clustered forward) and
// clustered deferred shading read. A cell is a screen tile bounded in depth by its surfaces (Forward+) or a cluster:
// a tile of lights.clusterTileSize pixels times one of lights.clusterSlices exponential depth slices between the
// near plane and the far side of the scene (glsl/shared/light_grid.h). Built each frame by two passes:
//   light grid cells (passes/light_grid_cells.h): each cell's view-space bounds, and which cells can take lights;
//   light assignment (passes/light_grid_assign.h): count, prefix sum, fill: compact lists in one pool.
// No light is ever dropped: a list that does not fit the pool is not written and its cell is shaded with every
// light (LightCullStats::counters.x counts those cells). Its buffers are frame-graph resources (Res::grid*).
#pragma once

#include <vector>

#include "gl/resources.h"
#include "glsl/shared/types.h"
#include "render/settings.h"

namespace lucent {

class FrameResources;
struct Frame;

class LightGrid {
 public:
  // Whether these settings shade from the light grid.
  static bool used(const Settings& settings);
  // The cells for a viewport: x across, y down, z depth slices, w cell side in pixels.
  static glm::uvec4 cells(const Settings& settings, int width, int height);
  // List entries in the pool: the capacity setting, but never more than every cell listing every light.
  static uint64_t pool(const Settings& settings, uint64_t cellCount, uint32_t lightCount);

  // This frame's uniforms, cleared headers and statistics, and every grid buffer bound. nearDistance/farDistance:
  // view distances of the near plane and of the farthest point of the scene; transparent: the frame draws
  // alpha-blended surfaces; samples: of the depth the cells are bounded by (MSAA).
  void prepare(const Frame& frame, float nearDistance, float farDistance, bool transparent, int samples);

  const gpu::LightGridUniforms& uniforms() const { return uniforms_; }
  bool clusters() const { return (uniforms_.options.y & LUCENT_GRID_CLUSTERS) != 0; }
  uint32_t cellCount() const { return uniforms_.cells.x * uniforms_.cells.y * uniforms_.cells.z; }
  int tileSize() const { return static_cast<int>(uniforms_.cells.w); }

  gpu::LightCullStats stats() const;        // of the last frame (waits for the GPU)
  std::vector<glm::uvec4> headers() const;  // per cell: list offset, light count, cursor, occupancy (tests)
  std::vector<uint32_t> lists() const;      // the pool (tests)
  uint32_t largeLightCount() const;         // binned: lights assigned a work group each last frame (tests)
  size_t bytes() const { return uniformBuffer_.bytes(); }

 private:
  gpu::LightGridUniforms uniforms_{};
  gl::Buffer uniformBuffer_;
  const FrameResources* resources_ = nullptr;
};

}  // namespace lucent
