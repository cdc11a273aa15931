// Chunks of neighbouring triangles and view-frustum culling (render/draw_chunks.h), against brute force.
#include "render/draw_chunks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>
#include <random>

#include "render/camera.h"

namespace lucent {
namespace {

// A grid of n x n quads (2 n^2 triangles) in the XZ plane, rows in order, as one primitive.
struct Grid {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  Primitive primitive;
};

Grid makeGrid(int n) {
  Grid g;
  for (int z = 0; z <= n; ++z)
    for (int x = 0; x <= n; ++x) g.vertices.push_back(Vertex{{float(x), 0.0f, float(z)}, {0, 1, 0}, {1, 0, 0, 1}, {}});
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      uint32_t a = uint32_t(z * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      for (uint32_t i : {a, c, b, b, c, d}) g.indices.push_back(i);
    }
  g.primitive.indexCount = uint32_t(g.indices.size());
  g.primitive.vertexCount = uint32_t(g.vertices.size());
  for (const Vertex& v : g.vertices) g.primitive.bounds.extend(v.position);
  return g;
}

std::vector<std::array<uint32_t, 3>> triangleList(const std::vector<uint32_t>& indices) {
  std::vector<std::array<uint32_t, 3>> out;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) out.push_back({indices[i], indices[i + 1], indices[i + 2]});
  return out;
}

TEST(DrawChunks, ChunksReorderTheSameTrianglesIntoCompactRunsThatBoundTheirVertices) {
  Grid g = makeGrid(64);  // 8,192 triangles
  std::vector<uint32_t> before = g.indices;
  std::vector<ChunkRange> chunks = chunkPrimitive(g.vertices, g.indices, g.primitive, 1024);
  ASSERT_EQ(chunks.size(), 8u);
  // The same triangles (each with its own winding), reordered.
  auto a = triangleList(before), b = triangleList(g.indices);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
  EXPECT_NE(before, g.indices);
  uint32_t next = 0;
  float area = 0.0f;
  for (const ChunkRange& c : chunks) {
    EXPECT_EQ(c.firstTriangle, next);
    EXPECT_LE(c.triangleCount, 1024u);
    next += c.triangleCount;
    Bounds brute;
    for (uint32_t t = c.firstTriangle; t < c.firstTriangle + c.triangleCount; ++t)
      for (int k = 0; k < 3; ++k) brute.extend(g.vertices[g.indices[3 * t + uint32_t(k)]].position);
    EXPECT_EQ(brute.min, c.bounds.min);
    EXPECT_EQ(brute.max, c.bounds.max);
    area += c.bounds.extent().x * c.bounds.extent().z;
  }
  EXPECT_EQ(next, 8192u);
  // Along the Morton curve eight runs of 1,024 triangles are 32 x 16 blocks of quads: their boxes tile the grid's
  // 64 x 64 once. (Rows in their original order would give 64 x 8 strips, which the last check rejects.)
  EXPECT_FLOAT_EQ(area, 64.0f * 64.0f);
  for (const ChunkRange& c : chunks) EXPECT_LE(std::max(c.bounds.extent().x, c.bounds.extent().z), 32.0f);
}

TEST(DrawChunks, SmallPrimitivesStayAsTheyAreInOneChunk) {
  Grid g = makeGrid(8);  // 128 triangles
  std::vector<uint32_t> before = g.indices;
  std::vector<ChunkRange> chunks = chunkPrimitive(g.vertices, g.indices, g.primitive, 1024);
  ASSERT_EQ(chunks.size(), 1u);
  EXPECT_EQ(chunks[0].triangleCount, 128u);
  EXPECT_EQ(before, g.indices);
  Primitive empty;
  EXPECT_TRUE(chunkPrimitive(g.vertices, g.indices, empty, 1024).empty());
}

TEST(DrawChunks, NonFinitePositionsKeepEveryTriangle) {
  Grid g = makeGrid(40);  // 3,200 triangles
  g.vertices[7].position.x = std::numeric_limits<float>::quiet_NaN();
  g.vertices[90].position.y = std::numeric_limits<float>::infinity();
  std::vector<uint32_t> before = g.indices;
  std::vector<ChunkRange> chunks = chunkPrimitive(g.vertices, g.indices, g.primitive, 1024);
  ASSERT_EQ(chunks.size(), 4u);
  auto a = triangleList(before), b = triangleList(g.indices);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_EQ(a, b);
}

// Brute force: is any point of a dense grid over the box inside the clip volume (|x|, |y| <= w, 0 <= z <= w)?
bool anySampleInside(const glm::mat4& viewProjection, const Bounds& box) {
  const int n = 8;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      for (int k = 0; k <= n; ++k) {
        glm::vec3 t(float(i) / n, float(j) / n, float(k) / n);
        glm::vec4 c = viewProjection * glm::vec4(box.min + t * box.extent(), 1.0f);
        if (c.w > 0.0f && std::abs(c.x) <= c.w && std::abs(c.y) <= c.w && c.z >= 0.0f && c.z <= c.w) return true;
      }
  return false;
}

TEST(DrawChunks, FrustumNeverExcludesAVisibleBoxAndExcludesMostInvisibleOnes) {
  // Perspective with a finite and an infinite far plane (zfar 0), and orthographic; reversed depth throughout.
  for (int kind = 0; kind < 3; ++kind) {
    glm::mat4 projection = kind == 0   ? perspectiveReversed(0.9f, 1.5f, 0.1f, 20.0f)
                           : kind == 1 ? perspectiveReversed(0.9f, 1.5f, 0.1f, 0.0f)
                                       : orthographicReversed(4.0f, 3.0f, 0.1f, 30.0f);
    glm::mat4 view = glm::lookAt(glm::vec3(0.3f, 1.0f, 4.0f), glm::vec3(0.0f, 0.2f, 0.0f), glm::vec3(0, 1, 0));
    glm::mat4 viewProjection = projection * view;
    Frustum frustum = Frustum::fromViewProjection(viewProjection);
    std::mt19937 random(7);
    std::uniform_real_distribution<float> position(-12.0f, 12.0f), size(0.01f, 2.0f);
    int visible = 0, excluded = 0, invisible = 0;
    for (int i = 0; i < 3000; ++i) {
      Bounds box;
      glm::vec3 p(position(random), position(random), position(random));
      box.extend(p);
      box.extend(p + glm::vec3(size(random), size(random), size(random)));
      bool inside = anySampleInside(viewProjection, box);
      bool out = frustum.excludes(box);
      visible += inside;
      invisible += !inside;
      excluded += out;
      EXPECT_FALSE(inside && out) << "a visible box excluded, camera " << kind;
    }
    EXPECT_GT(visible, 100);
    // Conservative only near the frustum's edges: most boxes no sample sees are excluded.
    EXPECT_GT(excluded * 10, invisible * 8) << "camera " << kind;
  }
}

TEST(DrawChunks, ViewDistanceOrdersBoxesNearestFirst) {
  Bounds near, far, around;
  near.extend(glm::vec3(0, 0, -3));
  near.extend(glm::vec3(1, 1, -2));
  far.extend(glm::vec3(0, 0, -9));
  far.extend(glm::vec3(1, 1, -8));
  around.extend(glm::vec3(-1));
  around.extend(glm::vec3(1));
  glm::vec3 eye(0.5f, 0.5f, 0.0f);
  EXPECT_FLOAT_EQ(viewDistance(near, eye, false), 2.0f);
  EXPECT_FLOAT_EQ(viewDistance(far, eye, false), 8.0f);
  EXPECT_FLOAT_EQ(viewDistance(around, eye, false), 0.0f);
  glm::vec3 forward(0, 0, -1);
  EXPECT_LT(viewDistance(near, forward, true), viewDistance(far, forward, true));
  EXPECT_FLOAT_EQ(viewDistance(near, forward, true), 2.0f);  // the nearest corner's depth along the view
}

}  // namespace
}  // namespace lucent
