// Cone tracing over the G-buffer (glsl/passes/cone_trace.comp): indirect diffuse (with ambient occlusion) and
// indirect specular into two half-float targets that the deferred lighting pass composes, or forward shading reads
// (over the cone g-buffer of its opaque surfaces, cone_gbuffer_pass.h). Runs every frame.
#pragma once

#include <optional>

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ConeTracePass final : public Pass {
 public:
  ConeTracePass();
  const char* name() const override { return "cone tracing"; }
  bool shouldRun(const Frame& frame) const override {
    return frame.voxels && (frame.settings.cone.diffuse || frame.settings.cone.specular);
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
  // voxel.thinWalls: the variant that reads the wall flags (LUCENT_THIN_WALLS), built the first time it is needed.
  // Its code in the plain program, even skipped, cost 45 % of the pass on an H100 (docs/BENCHMARKS.md, run 19).
  std::optional<gl::Program> thinWalls_;
};

}  // namespace lucent
