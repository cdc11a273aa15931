// G-buffer: rasterizes every draw once and stores what deferred lighting needs, thin because fill is scarce on
// compute-first GPUs (shared/docs/GPU.md). Formats and bytes per pixel:
//   albedo    GL_SRGB8_ALPHA8        4 B  base colour (sRGB storage), a = occlusion
//   normal    GL_RGBA16              8 B  octahedral normal (2 x 16 bit), roughness, metallic
//   emissive  GL_R11F_G11F_B10F      4 B  emitted radiance (max 65000 per channel)
//   depth     GL_DEPTH_COMPONENT32F  4 B  reversed depth
//   total                           20 B per pixel: 41.5 MB at 1920x1080, 166 MB at 3840x2160
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

constexpr int kGBufferBytesPerPixel = 20;

class GBufferPass final : public Pass {
 public:
  GBufferPass();
  const char* name() const override { return "g-buffer"; }
  bool shouldRun(const Frame& frame) const override {
    return frame.settings.render.shading == ShadingPath::deferred &&
           frame.settings.render.gbuffer == GBufferPath::raster;
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
