// Depth pre-pass: every draw's depth (alpha-masked materials tested) before the G-buffer, which then shades only
// the visible fragment of each pixel (GL_EQUAL). render.depthPrepass turns it off for deferred shading. Forward
// shading leaves alpha-blended draws out (they are drawn over the opaque depth, back to front).
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class DepthPrepass final : public Pass {
 public:
  DepthPrepass();
  const char* name() const override { return "depth pre-pass"; }
  // Forward shading always has one: it shades only the visible fragment, and light culling reads its depth. The
  // visibility G-buffer needs none (its one raster pass writes depth).
  bool shouldRun(const Frame& frame) const override {
    if (frame.settings.render.shading == ShadingPath::forward) return true;
    return frame.settings.render.depthPrepass && frame.settings.render.gbuffer == GBufferPath::raster;
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_, masked_;  // opaque draws (depth tested before the fragment stage); alpha-masked draws
};

}  // namespace lucent
