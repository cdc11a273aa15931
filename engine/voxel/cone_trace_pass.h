// Cone tracing over the G-buffer (glsl/passes/cone_trace.comp): indirect diffuse (with ambient occlusion) and
// indirect specular into two half-float targets that the deferred lighting pass composes. Runs every frame.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ConeTracePass final : public Pass {
 public:
  ConeTracePass();
  const char* name() const override { return "cone tracing"; }
  bool shouldRun(const Frame& frame) const override {
    // Forward shading traces its cones per fragment (forward.frag).
    return frame.voxels && (frame.settings.cone.diffuse || frame.settings.cone.specular) &&
           frame.settings.render.shading == ShadingPath::deferred;
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
