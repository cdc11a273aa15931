#include <gtest/gtest.h>

#include "scene/gltf_loader.h"

namespace lucent {
namespace {

TEST(Geometry, GeneratedNormalsAreAreaWeightedFaceNormals) {
  // Two triangles sharing vertex 0: one in the XY plane (area 0.5), one in the XZ plane (area 2).
  std::vector<Vertex> v(5);
  v[0].position = {0, 0, 0};
  v[1].position = {1, 0, 0};
  v[2].position = {0, 1, 0};
  v[3].position = {0, 0, 2};
  v[4].position = {2, 0, 0};
  std::vector<uint32_t> indices = {0, 1, 2, 0, 3, 4};
  generateNormals(v, indices);
  EXPECT_NEAR(glm::length(v[1].normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(v[3].normal - glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
  // Vertex 0: (0,0,1)*1 + (0,1,0)*4 (cross-product lengths are twice the areas), normalized.
  glm::vec3 expected = glm::normalize(glm::vec3(0, 4, 1));
  EXPECT_NEAR(glm::length(v[0].normal - expected), 0.0f, 1e-6f);
}

TEST(Geometry, GeneratedTangentsFollowTheUvGradient) {
  // A quad in XY with u along +X and v along -Y (glTF's v points down the image).
  std::vector<Vertex> v(4);
  v[0].position = {0, 0, 0}, v[0].texcoord = {0, 1};
  v[1].position = {1, 0, 0}, v[1].texcoord = {1, 1};
  v[2].position = {1, 1, 0}, v[2].texcoord = {1, 0};
  v[3].position = {0, 1, 0}, v[3].texcoord = {0, 0};
  for (Vertex& vertex : v) vertex.normal = {0, 0, 1};
  std::vector<uint32_t> indices = {0, 1, 2, 0, 2, 3};
  generateTangents(v, indices);
  for (const Vertex& vertex : v) {
    EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent) - glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
    // bitangent = sign * cross(n, t) must point along +v, which is -Y here.
    glm::vec3 bitangent = vertex.tangent.w * glm::cross(vertex.normal, glm::vec3(vertex.tangent));
    EXPECT_NEAR(glm::length(bitangent - glm::vec3(0, -1, 0)), 0.0f, 1e-6f);
  }
}

TEST(Geometry, DegenerateUvsStillGiveAUnitPerpendicularTangent) {
  std::vector<Vertex> v(3);
  v[0].position = {0, 0, 0};
  v[1].position = {1, 0, 0};
  v[2].position = {0, 1, 0};
  for (Vertex& vertex : v) vertex.normal = {0, 0, 1}, vertex.texcoord = {0.5f, 0.5f};
  generateTangents(v, {0, 1, 2});
  for (const Vertex& vertex : v) {
    EXPECT_NEAR(glm::length(glm::vec3(vertex.tangent)), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(glm::vec3(vertex.tangent), vertex.normal), 0.0f, 1e-6f);
  }
}

TEST(Geometry, TransformedBoundsContainEveryCorner) {
  Bounds b;
  b.extend(glm::vec3(-1, -2, -3));
  b.extend(glm::vec3(1, 2, 3));
  glm::mat4 m(0.0f);  // a 90-degree rotation about Z plus translation
  m[0] = {0, 1, 0, 0};
  m[1] = {-1, 0, 0, 0};
  m[2] = {0, 0, 1, 0};
  m[3] = {10, 0, 0, 1};
  Bounds t = transformBounds(b, m);
  EXPECT_EQ(t.min, glm::vec3(8, -1, -3));
  EXPECT_EQ(t.max, glm::vec3(12, 1, 3));
}

}  // namespace
}  // namespace lucent
