// Upsampling of downsampled cone tracing (glsl/passes/cone_upsample.comp): with cone.downsample = d > 1 the cone
// tracing pass traces one pixel of each d x d block (its nearest surface) into quarter- or sixteenth-size targets;
// this pass fills the full-size indirect targets from them, weighting the four nearest blocks' traces by how alike
// their surfaces are to each pixel's (view distance, normal). Over the same inputs as the cone tracing pass.
#pragma once

#include "passes/pass.h"

namespace lucent {

class ConeUpsamplePass final : public Pass {
 public:
  ConeUpsamplePass();
  const char* name() const override { return "cone upsampling"; }
  bool enabled(const Frame& frame) const override { return tracesCones(frame) && frame.settings.cone.downsample > 1; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
};

}  // namespace lucent
