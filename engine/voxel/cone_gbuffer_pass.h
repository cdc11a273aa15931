// Forward shading with GI: the opaque and alpha-masked surfaces' normal, roughness and metallic (gbuffer.frag's
// normal output, GL_RGBA16), depth, and the fragment's own gl_FragCoord.z (R32F: what forward.frag compares to
// tell its surface) at one sample per pixel, so the cone-tracing passes run in compute over them
// as they do over deferred shading's G-buffer. Forward shading then reads the indirect light per pixel; blended
// surfaces, which this pass leaves out, still trace their own cones per fragment. Tracing every opaque fragment's
// cones in forward.frag cost 79 ms at 1080p on an H200 (docs/BENCHMARKS.md, run 24): 35x the compute pass.
#pragma once

#include "render/frame.h"
#include "shader/program.h"

namespace lucent {

class ConeGBufferPass final : public Pass {
 public:
  ConeGBufferPass();
  const char* name() const override { return "cone g-buffer"; }
  bool shouldRun(const Frame& frame) const override {
    return frame.settings.render.shading == ShadingPath::forward && frame.voxels &&
           (frame.settings.cone.diffuse || frame.settings.cone.specular);
  }
  void execute(Frame& frame) override;

 private:
  gl::Program program_;
};

}  // namespace lucent
