// Deferred lighting (glsl/passes/lighting.comp): punctual lights per pixel (every light, or the lights of the
// pixel's tile when lights.culling = tiled, or of its cluster from the light grid when clustered), PCF shadows,
// emission, and the cone-traced indirect light when voxel GI is on. Tiled programs are compiled on first use for each
// (tile size, capacity). A frame without a light of finite range (only suns, say) shades every light per pixel
// even when lights.culling = tiled: no tile could leave one out.
#pragma once

#include <map>

#include "glsl/shared/types.h"
#include "passes/pass.h"
#include "shader/program.h"

namespace lucent {

class LightingPass final : public Pass {
 public:
  LightingPass();
  const char* name() const override { return "deferred lighting"; }
  bool enabled(const Frame& frame) const override { return frame.settings.render.shading == ShadingPath::deferred; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;
  std::vector<MemoryEntry> memory() const override;

  gpu::LightCullStats stats() const;                          // of the last frame (waits for the GPU)
  bool tiledLastFrame() const { return tiledLastFrame_; }     // whether the last frame culled lights per tile
  void tileEveryFrame(bool enable) { tileAlways_ = enable; }  // tests: cull per tile even without bounded lights
  // Tests: the next frames also write each tile's whole list ([count, indices...], light count + 1 entries per tile).
  void exportTileLists(bool enable) { exportLists_ = enable; }
  std::vector<uint32_t> tileLists() const;

 private:
  gl::Program bruteForce_, clustered_;
  std::map<std::pair<int, int>, gl::Program> tiled_;
  gl::Buffer stats_, lists_;
  bool exportLists_ = false;
  bool tiledLastFrame_ = false, tileAlways_ = false;
};

}  // namespace lucent
