// Visibility buffer (render.gbuffer = visibility, deferred shading): the only raster pass over the scene. Each pixel
// keeps its nearest surface's draw and triangle (RG32UI) and depth; alpha-masked materials cut their holes here.
// MaterialBinPass and GBufferResolvePass then fill the G-buffer in compute. On compute-first GPUs this replaces the
// depth pre-pass and the G-buffer's raster pass, which cost a triangle pass each plus a four-target fill.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class VisibilityPass final : public Pass {
 public:
  VisibilityPass();
  const char* name() const override { return "visibility buffer"; }
  bool shouldRun(const Frame& frame) const override {
    return usesVisibilityGBuffer(frame.settings) && !frame.targets.computeRaster;
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_, masked_;  // opaque draws (depth tested before the fragment stage); alpha-masked draws
};

}  // namespace lucent
