// Shadow maps for the shadowed lights (render/lights.h has their views): depth-only rendering of every draw into
// one layer per view. Runs when the lights, the geometry or its bias settings change, or every frame with
// shadow.updateEveryFrame.
#pragma once

#include "passes/pass.h"

namespace lucent {

class ShadowPass final : public Pass {
 public:
  ShadowPass();
  const char* name() const override { return "shadow maps"; }
  bool enabled(const Frame& frame) const override;
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
  gl::Framebuffer framebuffer_;
};

}  // namespace lucent
