#include "lighting/light_assign_pass.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "lighting/light_grid.h"

namespace lucent {

LightAssignPass::LightAssignPass() : scan_("light grid scan", {"passes/light_grid_scan.comp"}) {}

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
    if (binned) {
      GLuint lights = grid.uniforms().options.z;
      if (lights > 0) glDispatchCompute((lights + LUCENT_GRID_GROUP - 1) / LUCENT_GRID_GROUP, 1, 1);
    } else {
      GLuint cells = grid.cellCount(), x = std::min<GLuint>(cells, 65535u);
      glDispatchCompute(x, (cells + x - 1) / x, 1);
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  };
  dispatch(false);
  scan_.use();
  glDispatchCompute(1, 1, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
  dispatch(true);
}

}  // namespace lucent
