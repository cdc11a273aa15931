// Forward shading with GI: the opaque and alpha-masked surfaces' normal, roughness and metallic (gbuffer.frag's
// normal output, GL_RGBA16), depth, and the fragment's own gl_FragCoord.z (R32F: what forward.frag compares to
// tell its surface) at one sample per pixel, so the cone-tracing passes run in compute over them as they do over
// deferred shading's G-buffer. Forward shading then reads the indirect light per pixel; blended surfaces, which this
// pass leaves out, still trace their own cones per fragment (fragment-stage cones are ~35x slower than compute on
// compute-first GPUs: docs/BENCHMARKS.md).
#pragma once

#include "passes/pass.h"

namespace lucent {

class ConeGBufferPass final : public Pass {
 public:
  ConeGBufferPass();
  const char* name() const override { return "cone g-buffer"; }
  bool enabled(const Frame& frame) const override {
    return frame.settings.render.shading == ShadingPath::forward && tracesCones(frame);
  }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
};

}  // namespace lucent
