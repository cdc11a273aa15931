// Visibility buffer (render.gbuffer = visibility, deferred shading) drawn by the raster pipeline: the only raster
// pass over the scene. Each pixel keeps its nearest surface's draw and triangle (packed in R32UI when they fit,
// else RG32UI: passes/targets.h, VisibilityLayout) and depth; alpha-masked materials cut their holes here.
// material_bins.h and gbuffer_resolve.h then fill the G-buffer in compute. On compute-first GPUs this replaces the
// depth pre-pass and the G-buffer's raster pass, which cost a triangle pass each plus a four-target fill. With
// render.rasterizer = compute (and packed ids) the compute rasterizer draws it instead (visibility_raster.h).
#pragma once

#include "passes/pass.h"

namespace lucent {

class VisibilityPass final : public Pass {
 public:
  VisibilityPass();
  const char* name() const override { return "visibility buffer"; }
  bool enabled(const Frame& frame) const override;
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_, masked_;  // opaque draws (depth tested before the fragment stage); alpha-masked draws
};

// The visibility texture: R32UI when draw and triangle are packed, else RG32UI.
ResourceDesc visibilityDesc(const Frame& frame);

}  // namespace lucent
