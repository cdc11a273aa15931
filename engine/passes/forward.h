// Forward shading (glsl/passes/gbuffer.vert + forward.frag), render.shading = forward: after the depth pre-pass,
// opaque and alpha-masked draws are shaded where their depth equals the pre-pass's, then alpha-blended draws back
// to front (by their bounds' centres) without depth writes. Lights come from the light grid (Forward+ tiles or
// clusters) or, with brute-force culling, every light. With voxel GI, opaque surfaces read the indirect light the
// compute cone passes traced over them (cone_gbuffer.h); blended ones trace their cones per fragment.
// With MSAA the targets are multisampled and resolved into the HDR target (a box filter of linear radiance).
#pragma once

#include <map>
#include <tuple>

#include "passes/pass.h"

namespace lucent {

class ForwardPass final : public Pass {
 public:
  const char* name() const override { return "forward shading"; }
  bool enabled(const Frame& frame) const override { return frame.settings.render.shading == ShadingPath::forward; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  // (light grid, cone-traced GI, thin walls, directional bricks)
  std::map<std::tuple<bool, bool, bool, bool>, gl::Program> programs_;
  gl::Program background_;  // the environment map behind the scene (made when a scene has one)
};

}  // namespace lucent
