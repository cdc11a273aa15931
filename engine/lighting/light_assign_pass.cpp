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
  auto dispatch = [&](bool fill) {
    auto key = std::make_pair(binned, fill);
    auto it = assign_.find(key);
    if (it == assign_.end()) {
      std::vector<std::string> defines;
      if (binned) defines.push_back("LUCENT_ASSIGN_BINNED");
      if (fill) defines.push_back("LUCENT_PHASE_FILL");
      it = assign_
               .emplace(key, gl::Program(std::string("light assignment") + (binned ? " binned" : " brute force") +
                                             (fill ? " fill" : " count"),
                                         {"passes/light_grid_assign.comp"}, defines))
               .first;
    }
    it->second.use();
    // A work group per light (binned) or per cell (brute force), in two dimensions past 65535 groups.
    GLuint groups = binned ? grid.uniforms().options.z : grid.cellCount();
    GLuint x = std::min<GLuint>(groups, 65535u);
    if (groups > 0) glDispatchCompute(x, (groups + x - 1) / x, 1);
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
