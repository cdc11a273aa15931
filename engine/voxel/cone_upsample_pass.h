// Upsampling of downsampled cone tracing (glsl/passes/cone_upsample.comp): with cone.downsample = d > 1 the cone
// tracing pass traces one pixel of each d x d block (its nearest surface) into quarter- or sixteenth-size targets;
// this pass fills the full-size indirect targets from them, weighting the four nearest blocks' traces by how alike
// their surfaces are to each pixel's (view distance, normal). Over the same inputs as the cone tracing pass.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ConeUpsamplePass final : public Pass {
 public:
  ConeUpsamplePass();
  const char* name() const override { return "cone upsampling"; }
  bool shouldRun(const Frame& frame) const override {
    return frame.voxels && (frame.settings.cone.diffuse || frame.settings.cone.specular) &&
           frame.settings.cone.downsample > 1;
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
