#include "passes/light_grid_assign.h"

#include <algorithm>

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "render/light_grid.h"

namespace lucent {

namespace {

gl::ProgramDesc scanProgram(int phase) {
  const char* names[] = {"light grid scan blocks", "light grid scan block offsets", "light grid scan add"};
  return {names[phase], {"passes/light_grid_scan.comp"}, {{variant::scanPhase, phase}}};
}

}  // namespace

gl::ProgramDesc LightAssignPass::assignProgram(Kind kind, bool fill) {
  std::vector<gl::Define> defines;
  if (kind == Kind::binned) defines.emplace_back(variant::assignBinned);
  if (kind == Kind::large) defines.emplace_back(variant::assignLarge);
  if (fill) defines.emplace_back(variant::phaseFill);
  const char* names[] = {" brute force", " binned", " large lights"};
  return {std::string("light assignment") + names[static_cast<int>(kind)] + (fill ? " fill" : " count"),
          {"passes/light_grid_assign.comp"},
          defines};
}

std::vector<gl::ProgramDesc> LightAssignPass::programs() const {
  std::vector<gl::ProgramDesc> out = {scanProgram(0), scanProgram(1), scanProgram(2)};
  for (Kind kind : {Kind::bruteForce, Kind::binned, Kind::large})
    for (bool fill : {false, true}) out.push_back(assignProgram(kind, fill));
  return out;
}

LightAssignPass::LightAssignPass()
    : scan_{gl::Program(scanProgram(0)), gl::Program(scanProgram(1)), gl::Program(scanProgram(2))} {}

void LightAssignPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::gridCells);
  b.read(Res::lights);
  for (Res r : {Res::gridHeaders, Res::gridList, Res::gridBlocks, Res::gridStats}) b.write(r);
  if (frame.settings.lights.assignment == LightAssignment::binned) b.write(Res::gridLargeLights);
}

void LightAssignPass::execute(Frame& frame) {
  LightGrid& grid = *frame.grid;
  bool binned = frame.settings.lights.assignment == LightAssignment::binned;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_LIGHT_CULL_STATS,
                   frame.resources.buffer(Res::gridStats).get());
  auto program = [&](Kind kind, bool fill) -> gl::Program& {
    auto key = std::make_pair(kind, fill);
    auto it = assign_.find(key);
    if (it == assign_.end()) it = assign_.emplace(key, gl::Program(assignProgram(kind, fill))).first;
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
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, frame.resources.buffer(Res::gridLargeLights).get());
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
