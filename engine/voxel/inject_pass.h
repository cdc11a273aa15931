// Radiance injection: lights (with their shadow maps) and emission into the full-resolution radiance volume, by
// shadow-map scatter (the seed design's method) or per-voxel gather (voxel.injection). Runs when lights, shadows or
// geometry changed.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class InjectPass final : public Pass {
 public:
  InjectPass();
  const char* name() const override { return "inject radiance"; }
  bool shouldRun(const Frame& frame) const override { return frame.voxels && !frame.voxels->lightingValid; }
  void execute(Frame& frame) override;

 private:
  gl::Program scatter_, shade_;
};

}  // namespace lucent
