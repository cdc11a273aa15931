// Voxelization (glsl/passes/voxelize.*): every draw rasterized once along its triangles' dominant axes into the
// albedo, normal and emission volumes with atomic moving averages (voxel.voxelizer = rasterizer), or the same done
// by a compute shader, two dispatches per draw (voxel.voxelizer = compute, voxelize_compute.comp). Runs when the
// geometry changed: everything once (and when its settings or volumes change), then, when dynamic nodes move, only
// the box of voxels they left and entered: those voxels are cleared and every draw overlapping the box (static ones
// too, to restore what they had there) is voxelized into it alone.
#pragma once

#include "passes/pass.h"

namespace lucent {

class VoxelizePass final : public Pass {
 public:
  VoxelizePass();
  const char* name() const override { return "voxelize"; }
  bool enabled(const Frame& frame) const override { return frame.voxels != nullptr; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  void rasterize(Frame& frame, bool partial, const Bounds& region);
  void compute(Frame& frame, bool partial, const Bounds& region);

  gl::Program program_;
  gl::Program compute_, computeLarge_;  // compute voxelizer: 64 triangles a group; one large triangle a group
  int computeSlots_ = 0;                // the voxel.groupAverageSlots compute_ was built with
  gl::Program clear_;                   // clears the region to voxelize (voxel_clear.comp)
  gl::Framebuffer framebuffer_;         // no attachments: the fragment shader writes images only
  GLuint uploadedTable_ = 0;            // the page table (voxel.storage = bricks) and the map version it holds
  uint64_t uploadedVersion_ = 0;
};

}  // namespace lucent
