// Depth pre-pass: every draw's depth (alpha-masked materials tested) before the G-buffer, which then shades only
// the visible fragment of each pixel (GL_EQUAL). render.depthPrepass turns it off.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class DepthPrepass final : public Pass {
 public:
  DepthPrepass();
  const char* name() const override { return "depth pre-pass"; }
  bool shouldRun(const Frame& frame) const override { return frame.settings.render.depthPrepass; }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
