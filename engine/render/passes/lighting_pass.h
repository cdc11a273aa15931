// Deferred direct lighting (glsl/passes/lighting.comp): every punctual light per pixel, PCF shadows, emission.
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
  gl::Texture dummyShadowMaps_;  // bound when the scene has no shadowed light, so the sampler is always complete
  gl::Sampler dummySampler_;
};

}  // namespace lucent
