// Light grid, first pass (glsl/passes/light_grid_tiles.comp, light_grid_clusters.comp, light_grid_occupancy.comp):
// sizes the grid for the frame (render/light_grid.h), then each cell's view-space bounds from the depth pre-pass
// (tiles) or from its slice (clusters, after marking the clusters that hold a visible surface), and whether it can
// take lights at all. Creates the grid's buffers.
#pragma once

#include <map>
#include <tuple>

#include "passes/pass.h"

namespace lucent {

class LightGridCellsPass final : public Pass {
 public:
  const char* name() const override { return "light grid cells"; }
  bool enabled(const Frame& frame) const override { return frame.grid != nullptr; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  const gl::Program& program(const std::string& file, int tileSize, int samples);
  std::map<std::tuple<std::string, int, int>, gl::Program> programs_;
};

}  // namespace lucent
