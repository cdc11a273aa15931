// Chunks and view culling for the camera passes (visibility buffer, depth pre-pass, G-buffer, forward): a large
// primitive is one draw of triangles spread over the whole scene (Crytek Sponza: 24 draws of ~11,000 triangles), so
// neither culling nor ordering draws can skip or sort anything. GpuScene sorts each large primitive's triangles
// along a Morton curve of their centroids and splits it into chunks of at most kChunkTriangles neighbouring
// triangles with bounds of their own; camera passes then leave out chunks outside the view frustum and draw the
// rest nearest first, so the depth test rejects hidden fragments before they are shaded (render.frustumCulling,
// render.frontToBack). Plain CPU code, no GL: tests/unit/draw_chunks_test.cpp.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"

namespace lucent {

constexpr uint32_t kChunkTriangles = 1024;

struct ChunkRange {
  uint32_t firstTriangle;  // within the primitive
  uint32_t triangleCount;
  Bounds bounds;  // of its vertices, object space
};

// Reorders the primitive's triangles in `indices` (its range [firstIndex, firstIndex + indexCount)) along a Morton
// curve when it has more than maxTriangles, and returns its chunks: consecutive runs of at most maxTriangles (none
// for a primitive without triangles). A primitive of at most maxTriangles is left as it is, one chunk.
std::vector<ChunkRange> chunkPrimitive(const std::vector<Vertex>& vertices, std::vector<uint32_t>& indices,
                                       const Primitive& primitive, uint32_t maxTriangles = kChunkTriangles);

// The view volume of a clip-space transform with depth in [0, w] (GL_ZERO_TO_ONE, reversed or not): six planes, each
// (n, d) with n.p + d >= 0 inside.
struct Frustum {
  glm::vec4 planes[6];
  static Frustum fromViewProjection(const glm::mat4& viewProjection);
  // True when the box lies wholly outside one of the planes (conservative: a box near a corner of the frustum may
  // be kept though it is outside).
  bool excludes(const Bounds& box) const;
};

// The sort key that draws nearer boxes first: for a perspective camera at `eye`, the distance from it to the box
// (0 inside); for an orthographic camera looking along `direction`, the depth of the box's nearest corner.
float viewDistance(const Bounds& box, const glm::vec3& eyeOrDirection, bool orthographic);

}  // namespace lucent
