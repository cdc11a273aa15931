// Visibility buffer drawn by a compute rasterizer (render.rasterizer = compute, glsl/passes/visibility_raster.comp):
// the same per-pixel draw, triangle and reversed depth as VisibilityPass, for GPUs whose raster front end and
// fragment stage are a small part of the chip. One pass over the scene's triangles with 64-bit atomics (where the GL
// has GL_NV_shader_atomic_int64 and render.rasterInt64 is on), else two (depth, then ids at the winning depth),
// each: one setup dispatch per opaque draw (small triangles drawn there, large ones listed, those crossing the near
// plane or the guard band listed for clipping), the clipping, the listing of the large triangles' 32x32 tiles, then
// the tiles; then each alpha-masked draw the same way with its base colour bound. Last, a resolve copies the
// per-pixel words into the depth (R32F) and visibility (R32UI) textures.
// Its lists (RasterCounters per batch and pass, RasterTriangle per listed triangle, (triangle, tile) pairs) hold
// the triangles whose pixel-centre box is larger than LUCENT_RASTER_SMALL: room for 64 listed tiles per screen tile
// and a listed triangle per two of those; what does not fit draws itself (slower, counted). The clip list has room
// for every triangle; the per-pixel words take 8 bytes a pixel either way.
#pragma once

#include "passes/pass.h"

namespace lucent {

class VisibilityRasterPass final : public Pass {
 public:
  VisibilityRasterPass();
  // The same stage as VisibilityPass (one of the two runs), so timings and bench columns line up.
  const char* name() const override { return "visibility buffer"; }
  bool enabled(const Frame& frame) const override;
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  void build(bool int64);
  bool int64_ = false;
  // Per batch kind (opaque, alpha-masked): triangle setup, clipping, tile listing, tiles.
  struct Stages {
    gl::Program setup, clip, expand, tiles;
  };
  Stages opaque_, masked_;
  gl::Program resolve_;
};

}  // namespace lucent
