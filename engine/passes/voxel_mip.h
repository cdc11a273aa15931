// Anisotropic mipmaps of the radiance volume (glsl/passes/voxel_mip_base.comp, voxel_mip.comp), after an optional
// box or Gaussian pre-filter of the full-resolution level (voxel_filter.comp). One dispatch per level; runs after
// each injection.
#pragma once

#include "passes/pass.h"

namespace lucent {

// The filter and mip dispatches, shared with the second bounce (voxel_bounce.h), which rebuilds the mips after it.
class VoxelMipBuilder {
 public:
  VoxelMipBuilder();
  static std::vector<gl::ProgramDesc> programs();
  void build(Frame& frame) const;
  // The same mips from the voxels' emission alone (opaque where occupied): what emitted light looks like before it
  // has bounced.
  void buildFromEmission(Frame& frame) const;

 private:
  static void bindNormals(Frame& frame);
  void buildBase(Frame& frame, const gl::Program& base) const;
  void buildLevels(Frame& frame) const;
  gl::Program filter_, base_, level_, emissionBase_, fromPool_, baseBricks_, emissionBaseBricks_;
  mutable GLuint uploadedTable_ = 0;  // the directional page table (voxel.storage = bricks) and the version it holds
  mutable uint64_t uploadedVersion_ = 0;
};

class VoxelMipPass final : public Pass {
 public:
  const char* name() const override { return "voxel mipmaps"; }
  bool enabled(const Frame& frame) const override { return frame.voxels != nullptr; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override { return VoxelMipBuilder::programs(); }

 private:
  VoxelMipBuilder mips_;
};

// The volumes the mip pass creates, and writes again after the second bounce.
void declareVoxelMipOutputs(PassBuilder& b, const Frame& frame, bool create);
// What a cone tracer reads of the mipmaps: the directional volumes, and with voxel.storage = bricks level 0's pools.
void readVoxelDirectional(PassBuilder& b, const Frame& frame);

}  // namespace lucent
