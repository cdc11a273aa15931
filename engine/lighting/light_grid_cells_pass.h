// Light grid, first pass (glsl/passes/light_grid_tiles.comp, light_grid_clusters.comp, light_grid_occupancy.comp):
// each cell's view-space bounds from the depth pre-pass (tiles) or from its slice (clusters, after marking the
// clusters that hold a visible surface), and whether it can take lights at all.
#pragma once

#include <map>

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class LightGridCellsPass final : public Pass {
 public:
  const char* name() const override { return "light grid cells"; }
  bool shouldRun(const Frame& frame) const override { return frame.grid != nullptr; }
  void execute(Frame& frame) override;

 private:
  const gl::Program& program(const std::string& file, int tileSize, int samples);
  std::map<std::tuple<std::string, int, int>, gl::Program> programs_;
};

}  // namespace lucent
