// G-buffer by rasterization (render.gbuffer = raster): every draw once, storing what deferred lighting needs
// (passes/targets.h lists the formats: 20 B per pixel), thin because fill is scarce on compute-first GPUs
// (shared/docs/GPU.md). After the depth pre-pass it shades only each pixel's visible fragment.
#pragma once

#include "passes/pass.h"

namespace lucent {

class GBufferPass final : public Pass {
 public:
  GBufferPass();
  const char* name() const override { return "g-buffer"; }
  bool enabled(const Frame& frame) const override {
    return frame.settings.render.shading == ShadingPath::deferred &&
           frame.settings.render.gbuffer == GBufferPath::raster;
  }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
};

}  // namespace lucent
