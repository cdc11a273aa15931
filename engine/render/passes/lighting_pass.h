// Deferred lighting (glsl/passes/lighting.comp): every punctual light per pixel, PCF shadows, emission, and the
// cone-traced indirect light when voxel GI is on.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class LightingPass final : public Pass {
 public:
  LightingPass();
  const char* name() const override { return "deferred lighting"; }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
