// Visibility G-buffer, step 2: lists for each material the 8x8 tiles that show it (glsl/passes/material_bins.comp:
// count, offsets with each material's indirect dispatch, scatter), so GBufferResolvePass can resolve each material in
// one dispatch with its textures bound. Buffers (FrameTargets): materialBins, 32 B per material; materialTiles, 4 B
// per (tile, material) pair.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class MaterialBinPass final : public Pass {
 public:
  MaterialBinPass();
  const char* name() const override { return "material bins"; }
  bool shouldRun(const Frame& frame) const override { return usesVisibilityGBuffer(frame.settings); }
  void execute(Frame& frame) override;

 private:
  gl::Program count_, offsets_, scatter_;
};

}  // namespace lucent
