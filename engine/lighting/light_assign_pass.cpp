#include "lighting/light_assign_pass.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "lighting/light_grid.h"

namespace lucent {

LightAssignPass::LightAssignPass()
    : scan_{gl::Program("light grid scan blocks", {"passes/light_grid_scan.comp"}, {"LUCENT_SCAN_PHASE 0"}),
            gl::Program("light grid scan block offsets", {"passes/light_grid_scan.comp"}, {"LUCENT_SCAN_PHASE 1"}),
            gl::Program("light grid scan add", {"passes/light_grid_scan.comp"}, {"LUCENT_SCAN_PHASE 2"})} {}

void LightAssignPass::execute(Frame& frame) {
  LightGrid& grid = *frame.grid;
  bool binned = frame.settings.lights.assignment == LightAssignment::binned;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_LIGHT_CULL_STATS, grid.statsBuffer().get());
  auto program = [&](Kind kind, bool fill) -> gl::Program& {
    auto key = std::make_pair(kind, fill);
    auto it = assign_.find(key);
    if (it == assign_.end()) {
      std::vector<std::string> defines;
      if (kind == Kind::binned) defines.push_back("LUCENT_ASSIGN_BINNED");
      if (kind == Kind::large) defines.push_back("LUCENT_ASSIGN_LARGE");
      if (fill) defines.push_back("LUCENT_PHASE_FILL");
      const char* names[] = {" brute force", " binned", " large lights"};
      std::string name = std::string("light assignment") + names[static_cast<int>(kind)] + (fill ? " fill" : " count");
      it = assign_.emplace(key, gl::Program(name, {"passes/light_grid_assign.comp"}, defines)).first;
    }
    return it->second;
  };
  auto dispatch = [&](bool fill) {
    program(binned ? Kind::binned : Kind::bruteForce, fill).use();
    // A work group per LUCENT_GRID_GROUP lights (binned) or per cell (brute force), in two dimensions past 65535.
    GLuint groups = binned ? (grid.uniforms().options.z + LUCENT_GRID_GROUP - 1) / LUCENT_GRID_GROUP : grid.cellCount();
    GLuint x = std::min<GLuint>(groups, 65535u);
    if (groups > 0) glDispatchCompute(x, (groups + x - 1) / x, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
    if (!binned) return;
    // The lights with too many cells for the shared pass: a work group each, as many as the count phase listed.
    program(Kind::large, fill).use();
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, grid.largeLightBuffer().get());
    glDispatchComputeIndirect(0);
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  };
  dispatch(false);
  GLuint blocks = (grid.cellCount() + 1023) / 1024;
  for (int phase = 0; phase < 3; ++phase) {
    scan_[phase].use();
    glDispatchCompute(phase == 1 ? 1 : blocks, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  }
  dispatch(true);
}

}  // namespace lucent
