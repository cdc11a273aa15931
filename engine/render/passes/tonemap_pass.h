// Tone mapping (glsl/passes/tonemap.comp): exposure, the chosen operator, sRGB encoding into the 8-bit target.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ToneMapPass final : public Pass {
 public:
  ToneMapPass();
  const char* name() const override { return "tone map"; }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
