// Thin walls (glsl/lib/voxel_walls.glsl, glsl/passes/voxel_walls.comp): after each voxelization, the walls volume
// (how much of each directional texel blocks rays along x, y and z, which halves are walled off, where a wall's two
// faces share a texel) and from it the wall flags that cone samples read. Two dispatches per directional level.
// Depends on geometry only: light changes do not run it; voxel.thinWalls = false leaves it (and its volumes) out.
#pragma once

#include "passes/pass.h"

namespace lucent {

class VoxelWallPass final : public Pass {
 public:
  VoxelWallPass();
  const char* name() const override { return "voxel walls"; }
  bool enabled(const Frame& frame) const override { return frame.voxels && frame.settings.voxel.thinWalls; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program base_, level_, flags_;
};

}  // namespace lucent
