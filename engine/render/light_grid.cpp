#include "render/light_grid.h"

#include <algorithm>
#include <cmath>

#include "glsl/shared/bindings.h"
#include "passes/pass.h"
#include "render/frame_graph.h"

namespace lucent {

bool LightGrid::used(const Settings& settings) {
  LightCulling culling = settings.lights.culling;
  return culling == LightCulling::clustered ||
         (culling == LightCulling::tiled && settings.render.shading == ShadingPath::forward);
}

glm::uvec4 LightGrid::cells(const Settings& settings, int width, int height) {
  const LightSettings& s = settings.lights;
  bool clustered = s.culling == LightCulling::clustered;
  auto side = static_cast<uint32_t>(clustered ? s.clusterTileSize : s.tileSize);
  uint32_t slices = clustered ? static_cast<uint32_t>(s.clusterSlices) : 1u;
  return {(static_cast<uint32_t>(width) + side - 1) / side, (static_cast<uint32_t>(height) + side - 1) / side, slices,
          side};
}

uint64_t LightGrid::pool(const Settings& settings, uint64_t cellCount, uint32_t lightCount) {
  return std::min<uint64_t>(static_cast<uint64_t>(settings.lights.listCapacity),
                            std::max<uint64_t>(cellCount * lightCount, 1));
}

void LightGrid::prepare(const Frame& frame, float nearDistance, float farDistance, bool transparent, int samples) {
  const LightSettings& s = frame.settings.lights;
  resources_ = &frame.resources;
  bool clustered = s.culling == LightCulling::clustered;
  gpu::LightGridUniforms u{};
  u.cells = cells(frame.settings, frame.width, frame.height);
  uint32_t slices = u.cells.z;
  // Exponential slices need a positive near distance (an orthographic camera's may be 0) and a far one beyond it.
  float nearSlice = std::max({nearDistance, farDistance * 1e-5f, 1e-6f});
  float farSlice = std::max(farDistance * 1.01f, nearSlice * 1.01f);
  u.depth = glm::vec4(nearSlice, farSlice, static_cast<float>(slices) / std::log(farSlice / nearSlice), nearDistance);
  uint32_t flags = 0;
  if (clustered) {
    flags |= LUCENT_GRID_CLUSTERS;
    // A fragment shaded at its centroid may sit in a cluster none of its pixel's depth samples marked: with MSAA or
    // blended surfaces (not in the depth buffer at all) every cluster takes lights.
    if (s.clusterOccupancy && samples == 1 && !transparent) flags |= LUCENT_GRID_OCCUPANCY;
  } else {
    // With MSAA a fragment is shaded at its centroid, whose depth may lie a little outside its samples' depth cells.
    if (s.depthMask && !transparent && samples == 1) flags |= LUCENT_GRID_DEPTH_MASK;
    if (transparent) flags |= LUCENT_GRID_TRANSPARENT;
  }
  if (s.boxTest) flags |= LUCENT_GRID_BOX_TEST;
  uint32_t cellCount = u.cells.x * u.cells.y * u.cells.z;
  uint64_t entries = pool(frame.settings, cellCount, frame.lightCount);
  u.options = glm::uvec4(static_cast<uint32_t>(entries), flags, frame.lightCount, static_cast<uint32_t>(samples));
  u.assign = glm::uvec4(static_cast<uint32_t>(std::clamp(s.groupCellLimit, 0, 1024)), 0, 0, 0);
  uniforms_ = u;

  if (!uniformBuffer_) uniformBuffer_ = gl::Buffer("light grid uniforms", sizeof(gpu::LightGridUniforms));
  uniformBuffer_.update(&u, sizeof(u));
  const FrameResources& r = frame.resources;
  if (r.has(Res::gridLargeLights)) {
    const uint32_t none[4] = {0, 0, 1, 0};  // no work groups yet, none listed
    glNamedBufferSubData(r.buffer(Res::gridLargeLights).get(), 0, sizeof(none), none);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_LARGE_LIGHTS, r.buffer(Res::gridLargeLights).get());
  }
  glClearNamedBufferData(r.buffer(Res::gridHeaders).get(), GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glClearNamedBufferData(r.buffer(Res::gridStats).get(), GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_LIGHT_GRID, uniformBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_CELLS, r.buffer(Res::gridCells).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_HEADERS, r.buffer(Res::gridHeaders).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_LIST, r.buffer(Res::gridList).get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_BLOCKS, r.buffer(Res::gridBlocks).get());
}

namespace {
template <class T>
std::vector<T> readAll(const FrameResources* r, Res which) {
  if (!r || !r->has(which)) return {};
  const gl::Buffer& b = r->buffer(which);
  std::vector<T> out(b.bytes() / sizeof(T));
  if (!out.empty()) glGetNamedBufferSubData(b.get(), 0, static_cast<GLsizeiptr>(out.size() * sizeof(T)), out.data());
  return out;
}
}  // namespace

gpu::LightCullStats LightGrid::stats() const {
  std::vector<gpu::LightCullStats> all = readAll<gpu::LightCullStats>(resources_, Res::gridStats);
  return all.empty() ? gpu::LightCullStats{} : all[0];
}

uint32_t LightGrid::largeLightCount() const {
  std::vector<glm::uvec4> dispatch = readAll<glm::uvec4>(resources_, Res::gridLargeLights);
  return dispatch.empty() ? 0 : dispatch[0].w;
}

std::vector<glm::uvec4> LightGrid::headers() const { return readAll<glm::uvec4>(resources_, Res::gridHeaders); }

std::vector<uint32_t> LightGrid::lists() const { return readAll<uint32_t>(resources_, Res::gridList); }

}  // namespace lucent
