#include "lighting/light_grid.h"

#include <algorithm>
#include <cmath>

#include "glsl/shared/bindings.h"

namespace lucent {

bool LightGrid::used(const Settings& settings) {
  LightCulling culling = settings.lights.culling;
  return culling == LightCulling::clustered ||
         (culling == LightCulling::tiled && settings.render.shading == ShadingPath::forward);
}

void LightGrid::prepare(const Settings& settings, int width, int height, uint32_t lightCount, float nearDistance,
                        float farDistance, bool transparent, int samples) {
  const LightSettings& s = settings.lights;
  bool clustered = s.culling == LightCulling::clustered;
  uint32_t side = static_cast<uint32_t>(clustered ? s.clusterTileSize : s.tileSize);
  uint32_t slices = clustered ? static_cast<uint32_t>(s.clusterSlices) : 1u;
  gpu::LightGridUniforms u{};
  u.cells = glm::uvec4((static_cast<uint32_t>(width) + side - 1) / side, (static_cast<uint32_t>(height) + side - 1) / side,
                       slices, side);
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
  // The pool: the capacity setting, but never more than every cell listing every light.
  uint64_t pool = std::min<uint64_t>(static_cast<uint64_t>(s.listCapacity),
                                     std::max<uint64_t>(static_cast<uint64_t>(cellCount) * lightCount, 1));
  u.options = glm::uvec4(static_cast<uint32_t>(pool), flags, lightCount, static_cast<uint32_t>(samples));
  u.assign = glm::uvec4(static_cast<uint32_t>(std::clamp(s.groupCellLimit, 0, 1024)), 0, 0, 0);
  uniforms_ = u;

  if (!uniformBuffer_) uniformBuffer_ = gl::Buffer("light grid uniforms", sizeof(gpu::LightGridUniforms));
  uniformBuffer_.update(&u, sizeof(u));
  if (cells_.bytes() != cellCount * sizeof(gpu::LightGridCell)) {
    cells_ = gl::Buffer("light grid cells", cellCount * sizeof(gpu::LightGridCell));
    headers_ = gl::Buffer("light grid headers", cellCount * sizeof(glm::uvec4));
    blocks_ = gl::Buffer("light grid scan blocks", 2 * ((cellCount + 1023) / 1024) * sizeof(uint32_t));
  }
  if (list_.bytes() != pool * sizeof(uint32_t)) list_ = gl::Buffer("light grid lists", pool * sizeof(uint32_t));
  if (!stats_) stats_ = gl::Buffer("light grid stats", sizeof(gpu::LightCullStats));
  size_t largeBytes = (4 + static_cast<size_t>(std::max(lightCount, 1u))) * sizeof(uint32_t);
  if (s.assignment == LightAssignment::binned && largeLights_.bytes() != largeBytes)
    largeLights_ = gl::Buffer("light grid large lights", largeBytes);
  if (largeLights_) {
    const uint32_t none[4] = {0, 0, 1, 0};  // no work groups yet, none listed
    glNamedBufferSubData(largeLights_.get(), 0, sizeof(none), none);
  }
  glClearNamedBufferData(headers_.get(), GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glClearNamedBufferData(stats_.get(), GL_RGBA32UI, GL_RGBA_INTEGER, GL_UNSIGNED_INT, nullptr);
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_LIGHT_GRID, uniformBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_CELLS, cells_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_HEADERS, headers_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_LIST, list_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_BLOCKS, blocks_.get());
  if (largeLights_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_GRID_LARGE_LIGHTS, largeLights_.get());
}

gpu::LightCullStats LightGrid::stats() const {
  gpu::LightCullStats out{};
  if (stats_) glGetNamedBufferSubData(stats_.get(), 0, sizeof(out), &out);
  return out;
}

uint32_t LightGrid::largeLightCount() const {
  glm::uvec4 dispatch(0);
  if (largeLights_) glGetNamedBufferSubData(largeLights_.get(), 0, sizeof(dispatch), &dispatch);
  return dispatch.w;
}

std::vector<glm::uvec4> LightGrid::headers() const {
  std::vector<glm::uvec4> out(headers_.bytes() / sizeof(glm::uvec4));
  if (!out.empty()) glGetNamedBufferSubData(headers_.get(), 0, static_cast<GLsizeiptr>(headers_.bytes()), out.data());
  return out;
}

std::vector<uint32_t> LightGrid::lists() const {
  std::vector<uint32_t> out(list_.bytes() / sizeof(uint32_t));
  if (!out.empty()) glGetNamedBufferSubData(list_.get(), 0, static_cast<GLsizeiptr>(list_.bytes()), out.data());
  return out;
}

}  // namespace lucent
