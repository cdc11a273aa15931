// Shadow maps for directional and spot lights: depth-only rendering of every draw into one layer per light.
// Re-rendered only when lights or shadow settings change (the scene is static here), or every frame when
// shadow.updateEveryFrame is set.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ShadowPass final : public Pass {
 public:
  ShadowPass();
  const char* name() const override { return "shadow maps"; }
  bool shouldRun(const Frame& frame) const override;
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
