// Radiance injection (glsl/passes/inject_scatter.comp, inject_shade.comp): lights (with their shadow maps) and
// emission into the full-resolution radiance volume, by shadow-map scatter (the seed design's method) or per-voxel
// gather (voxel.injection). Runs when the voxels, the lights or the shadow maps changed.
#pragma once

#include "passes/pass.h"

namespace lucent {

class InjectPass final : public Pass {
 public:
  InjectPass();
  const char* name() const override { return "inject radiance"; }
  bool enabled(const Frame& frame) const override { return frame.voxels != nullptr; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program scatter_, shade_;
};

}  // namespace lucent
