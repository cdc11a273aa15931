// Tone mapping (glsl/passes/tonemap.comp): exposure, the chosen operator, sRGB encoding into the 8-bit target.
#pragma once

#include "passes/pass.h"

namespace lucent {

class ToneMapPass final : public Pass {
 public:
  ToneMapPass();
  const char* name() const override { return "tone map"; }
  bool enabled(const Frame&) const override { return true; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
};

}  // namespace lucent
