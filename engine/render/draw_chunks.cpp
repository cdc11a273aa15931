#include "render/draw_chunks.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lucent {
namespace {

// The bits of a 10-bit integer spread to every third bit.
uint32_t spreadBits(uint32_t x) {
  x &= 0x3ffu;
  x = (x | (x << 16)) & 0x030000ffu;
  x = (x | (x << 8)) & 0x0300f00fu;
  x = (x | (x << 4)) & 0x030c30c3u;
  x = (x | (x << 2)) & 0x09249249u;
  return x;
}

}  // namespace

std::vector<ChunkRange> chunkPrimitive(const std::vector<Vertex>& vertices, std::vector<uint32_t>& indices,
                                       const Primitive& primitive, uint32_t maxTriangles) {
  uint32_t triangles = primitive.indexCount / 3;
  auto corner = [&](uint32_t triangle, uint32_t k) {
    return vertices[primitive.firstVertex + indices[primitive.firstIndex + 3 * triangle + k]].position;
  };
  if (triangles > maxTriangles) {
    // Morton code of each centroid in a cube around the primitive's bounds, 10 bits per axis (a cube: cells
    // stretched along a thin axis would order flat meshes by height first); a stable sort keeps the original order
    // (and so its vertex-cache locality) among triangles of one cell.
    glm::vec3 extent = primitive.bounds.extent();
    glm::vec3 lo = primitive.bounds.min, size(std::max({extent.x, extent.y, extent.z, 1e-30f}));
    std::vector<uint32_t> codes(triangles), order(triangles);
    for (uint32_t t = 0; t < triangles; ++t) {
      glm::vec3 c = (corner(t, 0) + corner(t, 1) + corner(t, 2)) / 3.0f;
      glm::vec3 f = (c - lo) / size * 1024.0f;
      glm::uvec3 cell(0u);
      for (int a = 0; a < 3; ++a)  // a non-finite position sorts as 0 (the conversion of NaN would be undefined)
        if (std::isfinite(f[a])) cell[a] = static_cast<uint32_t>(std::clamp(f[a], 0.0f, 1023.0f));
      codes[t] = spreadBits(cell.x) | (spreadBits(cell.y) << 1) | (spreadBits(cell.z) << 2);
    }
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return codes[a] < codes[b]; });
    std::vector<uint32_t> sorted(primitive.indexCount);
    for (uint32_t t = 0; t < triangles; ++t)
      for (uint32_t k = 0; k < 3; ++k) sorted[3 * t + k] = indices[primitive.firstIndex + 3 * order[t] + k];
    std::copy(sorted.begin(), sorted.end(), indices.begin() + primitive.firstIndex);
  }
  std::vector<ChunkRange> chunks;
  for (uint32_t first = 0; first < triangles; first += maxTriangles) {
    ChunkRange chunk{first, std::min(maxTriangles, triangles - first), {}};
    for (uint32_t t = first; t < first + chunk.triangleCount; ++t)
      for (uint32_t k = 0; k < 3; ++k) chunk.bounds.extend(corner(t, k));
    chunks.push_back(chunk);
  }
  return chunks;
}

Frustum Frustum::fromViewProjection(const glm::mat4& m) {
  // Rows of the matrix (glm is column-major): clip = (r0.p, r1.p, r2.p, r3.p) for p = (x, y, z, 1).
  auto row = [&](int i) { return glm::vec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
  glm::vec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  Frustum f{};
  f.planes[0] = r3 + r0;  // x >= -w
  f.planes[1] = r3 - r0;  // x <= w
  f.planes[2] = r3 + r1;  // y >= -w
  f.planes[3] = r3 - r1;  // y <= w
  f.planes[4] = r2;       // z >= 0
  f.planes[5] = r3 - r2;  // z <= w
  return f;
}

bool Frustum::excludes(const Bounds& box) const {
  if (box.empty()) return true;
  for (const glm::vec4& plane : planes) {
    // The box's corner farthest along the plane's normal: if even it is outside, the whole box is.
    glm::vec3 far(plane.x >= 0.0f ? box.max.x : box.min.x, plane.y >= 0.0f ? box.max.y : box.min.y,
                  plane.z >= 0.0f ? box.max.z : box.min.z);
    if (glm::dot(glm::vec3(plane), far) + plane.w < 0.0f) return true;
  }
  return false;
}

float viewDistance(const Bounds& box, const glm::vec3& eyeOrDirection, bool orthographic) {
  if (orthographic) {
    glm::vec3 d = eyeOrDirection;
    glm::vec3 nearest(d.x >= 0.0f ? box.min.x : box.max.x, d.y >= 0.0f ? box.min.y : box.max.y,
                      d.z >= 0.0f ? box.min.z : box.max.z);
    return glm::dot(nearest, d);
  }
  glm::vec3 closest = glm::clamp(eyeOrDirection, box.min, box.max);
  return glm::length(closest - eyeOrDirection);
}

}  // namespace lucent
