// Visibility G-buffer, step 3: fills the G-buffer (albedo, normal, emissive; depth came from the visibility buffer)
// in compute, one indirect dispatch per material over its tiles with its textures bound
// (glsl/passes/gbuffer_resolve.comp). The same material evaluation and encoding as the raster G-buffer pass; only
// the texture level of detail differs (analytic per-pixel derivatives instead of the rasterizer's 2x2 quads).
#pragma once

#include "passes/pass.h"

namespace lucent {

class GBufferResolvePass final : public Pass {
 public:
  GBufferResolvePass();
  const char* name() const override { return "g-buffer resolve"; }
  bool enabled(const Frame& frame) const override { return usesVisibilityGBuffer(frame.settings); }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
};

}  // namespace lucent
