// Voxelization (glsl/passes/voxelize.*): every draw rasterized once along its triangles' dominant axes into the
// albedo, normal and emission volumes with atomic moving averages. Runs only when the geometry changed.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class VoxelizePass final : public Pass {
 public:
  VoxelizePass();
  const char* name() const override { return "voxelize"; }
  bool shouldRun(const Frame& frame) const override { return frame.voxels && !frame.voxels->geometryValid; }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
  gl::Framebuffer framebuffer_;  // no attachments: the fragment shader writes images only
};

}  // namespace lucent
