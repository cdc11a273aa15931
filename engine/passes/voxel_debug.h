// Debug views of the voxel volumes (glsl/passes/voxel_debug.comp), ray-marched from the camera into the HDR image:
// albedo, normal, emission, and radiance by mip level and direction (render.voxelViewLevel / voxelViewDirection).
#pragma once

#include <optional>

#include "passes/pass.h"

namespace lucent {

class VoxelDebugPass final : public Pass {
 public:
  VoxelDebugPass();
  const char* name() const override { return "voxel debug view"; }
  bool enabled(const Frame& frame) const override {
    DebugView view = frame.settings.render.debugView;
    return frame.voxels && view >= DebugView::voxelAlbedo && view <= DebugView::voxelRadiance;
  }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
  std::optional<gl::Program> bricks_;  // voxel.storage = bricks, built on first use
};

}  // namespace lucent
