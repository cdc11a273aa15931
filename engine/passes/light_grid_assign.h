// Light grid, second pass (glsl/passes/light_grid_assign.comp, light_grid_scan.comp): counts each cell's lights,
// turns the counts into offsets in one pool, and fills the lists; lights.assignment picks a work group per cell
// (brute force) or binned: lights visit only the cells they may touch, 64 lights a work group sharing the work,
// and lights that may touch more than lights.groupCellLimit cells a work group each (an indirect dispatch of those
// the count phase found).
#pragma once

#include <map>

#include "passes/pass.h"

namespace lucent {

class LightAssignPass final : public Pass {
 public:
  LightAssignPass();
  const char* name() const override { return "light assignment"; }
  bool enabled(const Frame& frame) const override { return frame.grid != nullptr; }
  void declare(PassBuilder& b, const Frame& frame) const override;
  void execute(Frame& frame) override;
  std::vector<gl::ProgramDesc> programs() const override;

 private:
  gl::Program scan_[3];  // prefix-sum phases: blocks, block offsets, add
  enum class Kind { bruteForce, binned, large };
  static gl::ProgramDesc assignProgram(Kind kind, bool fill);
  std::map<std::pair<Kind, bool>, gl::Program> assign_;  // (kind, fill phase)
};

}  // namespace lucent
