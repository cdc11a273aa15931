// Light bouncing in the volume (glsl/passes/voxel_bounce.comp): occupied voxels gather their diffuse cones through
// the directional mipmaps and keep what they reflect as their bounce light, which the radiance volume holds beside
// the direct light and emission. Every source's light bounces alike: emission is in the radiance the gathers see,
// as the shadow-mapped direct light is.
//   voxel.feedback (default): one gather per frame for one class of voxels (1 / voxel.feedbackStagger of them),
//   through the mipmaps of the frame before, so the bounce light of frame t holds t bounces and converges to every
//   bounce, geometrically (the rate is the scene's albedo times how much the cones see of other surfaces). The
//   radiance is updated in place (+ new - old bounce light), so a gather needs no new injection, and injection adds
//   the stored bounce light back: after lights or geometry change it starts from the last answer. Each gather adds
//   up how much the bounce light changed; once a sweep over all classes changed it by less than
//   voxel.feedbackTolerance of its total, the pass stops until something it reads changes (the statistics come back
//   a few frames late, so it never waits on the GPU).
//   Without feedback: voxel.bounces = N bounces after every source, in the frame the lighting changes: injected
//   direct light is its first bounce, and emitted light gets its first one from a gather through mips of the
//   emission alone; then N - 1 gathers of every voxel, each through mips rebuilt from the one before.
#pragma once

#include <array>
#include <map>
#include <optional>

#include "passes/voxel_mip.h"
#include "voxel/voxel_volume.h"

namespace lucent {

class VoxelBouncePass final : public Pass {
 public:
  VoxelBouncePass();
  ~VoxelBouncePass() override;
  const char* name() const override { return "voxel bounce"; }
  bool enabled(const Frame& frame) const override {
    const VoxelSettings& v = frame.settings.voxel;
    return frame.voxels && (v.feedback || v.bounces >= 2 || (v.bounces == 1 && frame.voxels->hasEmission));
  }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;
  std::vector<MemoryEntry> memory() const override;

 private:
  void gather(Frame& frame, GLuint mask, GLuint phase, bool first, bool stats);
  void readStatistics(VoxelVolume& volume, int stagger, double tolerance, bool wait);

  gl::Program bounce_;
  std::map<int, gl::Program> variants_;  // thin walls (1), bricks (2): built on first use
  VoxelMipBuilder mips_;
  // Convergence statistics of the last gathers, read back when their fences have passed.
  struct Pending {
    gl::Buffer stats;
    GLsync fence = nullptr;
    int epoch = -1, gather = -1;
  };
  std::array<Pending, 4> pending_;
  int epoch_ = 0;        // a new epoch starts whenever something other than the feedback itself changed
  int sweepFilled_ = 0;  // classes of the current sweep whose statistics arrived
  double sweepChange_ = 0, sweepTotal_ = 0;
};

}  // namespace lucent
