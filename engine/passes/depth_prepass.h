// Depth pre-pass: every draw's depth (alpha-masked materials tested) before the G-buffer, which then shades only
// the visible fragment of each pixel (GL_EQUAL). render.depthPrepass turns it off for deferred shading. Forward
// shading always has one (it shades only the visible fragment, and light culling reads its depth) and leaves
// alpha-blended draws out (they are drawn over the opaque depth, back to front). The visibility G-buffer needs none
// (its one raster pass writes depth).
#pragma once

#include "passes/pass.h"

namespace lucent {

class DepthPrepass final : public Pass {
 public:
  DepthPrepass();
  const char* name() const override { return "depth pre-pass"; }
  bool enabled(const Frame& frame) const override;
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_, masked_;  // opaque draws (depth tested before the fragment stage); alpha-masked draws
};

}  // namespace lucent
