// Visibility G-buffer, step 2: lists for each material the 8x8 tiles that show it (glsl/passes/material_bins.comp:
// count, offsets with each material's indirect dispatch, scatter), so the resolve (gbuffer_resolve.h) can resolve
// each material in one dispatch with its textures bound. Buffers: materialBins, 32 B per material; materialTiles,
// 4 B per (tile, material) pair: each tile is listed once per material it shows, at most min(64, materials) times.
#pragma once

#include "passes/pass.h"

namespace lucent {

class MaterialBinPass final : public Pass {
 public:
  MaterialBinPass();
  const char* name() const override { return "material bins"; }
  bool enabled(const Frame& frame) const override { return usesVisibilityGBuffer(frame.settings); }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program count_, offsets_, scatter_;
};

}  // namespace lucent
