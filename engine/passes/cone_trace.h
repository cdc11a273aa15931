// Cone tracing over the G-buffer (glsl/passes/cone_trace.comp): indirect diffuse (with ambient occlusion) and
// indirect specular into two half-float targets that the deferred lighting pass composes, or forward shading reads
// (over the cone g-buffer of its opaque surfaces, cone_gbuffer.h). With cone.downsample = d > 1 it traces one pixel
// of each d x d block into the small targets that cone_upsample.h fills the full ones from. Runs every frame.
#pragma once

#include <map>

#include "passes/pass.h"

namespace lucent {

class ConeTracePass final : public Pass {
 public:
  ConeTracePass();
  const char* name() const override { return "cone tracing"; }
  bool enabled(const Frame& frame) const override { return tracesCones(frame); }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program program_;
  // voxel.thinWalls: the variant that reads the wall flags, built the first time it is needed. Its code in the
  // plain program, even skipped, cost 45 % of the pass on an H100 (docs/HISTORY.md).
  std::map<int, gl::Program> variants_;  // thin walls (1), bricks (2): built on first use
};

// The voxel volumes every cone tracer reads: the traced radiance, the directional mips, the wall flags with
// voxel.thinWalls.
void readVoxelVolumes(PassBuilder& b, const Frame& frame);
// The full-resolution indirect targets (created by cone tracing, or by the upsampling when it downsamples).
void createIndirectTargets(PassBuilder& b, const Frame& frame);

}  // namespace lucent
