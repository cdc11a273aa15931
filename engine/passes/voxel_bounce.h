// Second bounce (voxel.bounces = 2, glsl/passes/voxel_bounce.comp): every occupied voxel cone-traces the diffuse
// cone set around its normal through the first-bounce mipmaps and adds the light it reflects to its own radiance;
// the mipmaps are then rebuilt from the result. It rewrites the radiance in place, so whenever it runs the
// injection runs first (the frame graph sees to it).
#pragma once

#include <optional>

#include "passes/voxel_mip.h"

namespace lucent {

class VoxelBouncePass final : public Pass {
 public:
  VoxelBouncePass();
  const char* name() const override { return "voxel bounce"; }
  bool enabled(const Frame& frame) const override { return frame.voxels && frame.settings.voxel.bounces >= 2; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program bounce_;
  std::optional<gl::Program> thinWalls_;  // voxel.thinWalls' variant, built on first use
  VoxelMipBuilder mips_;
};

}  // namespace lucent
