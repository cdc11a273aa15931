// Anisotropic mipmaps of the radiance volume (glsl/passes/voxel_mip*.comp), after an optional box or Gaussian
// pre-filter of the full-resolution level (voxel_filter.comp). One dispatch per level; runs after each injection.
// With voxel.bounces = 2 it then adds a second bounce to every voxel (voxel_bounce.comp) and builds the mips again.
#pragma once

#include <optional>

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class VoxelMipPass final : public Pass {
 public:
  VoxelMipPass();
  const char* name() const override { return "voxel mipmaps"; }
  bool shouldRun(const Frame& frame) const override { return frame.voxels && !frame.voxels->lightingValid; }
  void execute(Frame& frame) override;

 private:
  void buildMips(VoxelVolume& volume);
  gl::Program filter_, base_, level_, bounce_;
  std::optional<gl::Program> thinWallsBounce_;  // voxel.thinWalls' variant of the bounce, built on first use
};

}  // namespace lucent
