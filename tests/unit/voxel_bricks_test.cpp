// The brick map of voxel.storage = bricks (voxel/bricks.h) against brute force: the bricks a triangle occupies are
// exactly those holding a voxel it overlaps (each voxel grown by the map's margin), tested voxel by voxel; every
// occupied brick has a place of its own in the pool.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "voxel/bricks.h"

namespace lucent {
namespace {

using Triangle = std::array<glm::vec3, 3>;

// Brute force: every voxel of the volume against the triangle, each grown by `margin` voxels.
std::set<size_t> bricksOfOverlappedVoxels(const Triangle& t, int resolution, float voxelSize, float margin) {
  std::set<size_t> out;
  int n = resolution / LUCENT_BRICK_SIZE;
  glm::dvec3 half(0.5 * voxelSize + static_cast<double>(margin) * voxelSize);
  for (int z = 0; z < resolution; ++z)
    for (int y = 0; y < resolution; ++y)
      for (int x = 0; x < resolution; ++x) {
        glm::dvec3 center = (glm::dvec3(x, y, z) + 0.5) * static_cast<double>(voxelSize);
        if (!triangleOverlapsBox(center, half, t[0], t[1], t[2])) continue;
        glm::ivec3 b = glm::ivec3(x, y, z) / LUCENT_BRICK_SIZE;
        out.insert(static_cast<size_t>(b.x) + static_cast<size_t>(n) * (b.y + static_cast<size_t>(n) * b.z));
      }
  return out;
}

std::set<size_t> markedBricks(const BrickMap& map) {
  std::set<size_t> out;
  for (size_t i = 0; i < map.pages.size(); ++i)
    if (map.pages[i] != 0u) out.insert(i);
  return out;
}

// Every present page decodes to a place inside the pool, and no two share one.
void expectUniquePlaces(const BrickMap& map) {
  std::set<std::array<uint32_t, 3>> places;
  uint32_t mask = (1u << LUCENT_BRICK_COORD_BITS) - 1u;
  for (uint32_t page : map.pages) {
    if (page == 0u) continue;
    ASSERT_NE(page & LUCENT_BRICK_PRESENT, 0u);
    std::array<uint32_t, 3> p = {page & mask, (page >> LUCENT_BRICK_COORD_BITS) & mask,
                                 (page >> (2 * LUCENT_BRICK_COORD_BITS)) & mask};
    EXPECT_LT(p[0], static_cast<uint32_t>(map.poolBricks.x));
    EXPECT_LT(p[1], static_cast<uint32_t>(map.poolBricks.y));
    EXPECT_LT(p[2], static_cast<uint32_t>(map.poolBricks.z));
    EXPECT_TRUE(places.insert(p).second) << "two bricks share a pool place";
  }
  EXPECT_EQ(places.size(), map.count);
  EXPECT_LE(map.count, map.capacity());
}

TEST(VoxelBricks, ATrianglesBricksAreThoseOfTheVoxelsItOverlaps) {
  // Random triangles in a 32^3 volume of 0.1 m voxels (4^3 bricks): large ones across bricks, small ones inside
  // one, thin slivers, and triangles lying exactly on brick faces; margins of the exact and the neighbours' reach.
  const int resolution = 32;
  const float voxelSize = 0.1f, side = resolution * voxelSize;
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(0.0f, side);
  std::vector<Triangle> triangles;
  for (int i = 0; i < 12; ++i)
    triangles.push_back({glm::vec3(u(random), u(random), u(random)), glm::vec3(u(random), u(random), u(random)),
                         glm::vec3(u(random), u(random), u(random))});
  for (int i = 0; i < 12; ++i) {
    glm::vec3 c(u(random), u(random), u(random));
    triangles.push_back({c, c + glm::vec3(0.07f, 0.01f, 0.0f), c + glm::vec3(0.0f, 0.05f, 0.06f)});
  }
  triangles.push_back(
      {glm::vec3(0.3f, 0.8f, 0.8f), glm::vec3(2.9f, 0.8f, 0.8f), glm::vec3(1.0f, 0.8f, 2.5f)});  // y = 1 brick
  triangles.push_back({glm::vec3(0.1f, 0.2f, 0.3f), glm::vec3(3.0f, 2.9f, 0.31f), glm::vec3(0.12f, 0.21f, 0.33f)});
  for (float margin : {0.05f, 1.05f}) {
    for (size_t i = 0; i < triangles.size(); ++i) {
      SCOPED_TRACE("margin " + std::to_string(margin) + ", triangle " + std::to_string(i));
      const Triangle& t = triangles[i];
      BrickMap map = makeBrickMap(resolution, glm::vec3(0.0f), voxelSize, margin);
      uint32_t added = markTriangle(map, t[0], t[1], t[2]);
      std::set<size_t> expected = bricksOfOverlappedVoxels(t, resolution, voxelSize, margin);
      EXPECT_EQ(markedBricks(map), expected);
      EXPECT_EQ(added, expected.size());
      EXPECT_EQ(markTriangle(map, t[0], t[1], t[2]), 0u) << "marking again adds nothing";
    }
  }
}

TEST(VoxelBricks, EveryOccupiedBrickGetsAPoolPlaceOfItsOwnAndNewOnesAreAppendedOrGrowThePool) {
  const int resolution = 64;
  BrickMap map = makeBrickMap(resolution, glm::vec3(-1.0f), 2.0f / resolution, 0.05f);
  // A floor: one layer of bricks (8 x 8), laid out with exactly that room.
  markTriangle(map, {-1, -0.99f, -1}, {1, -0.99f, -1}, {1, -0.99f, 1});
  markTriangle(map, {-1, -0.99f, -1}, {1, -0.99f, 1}, {-1, -0.99f, 1});
  EXPECT_EQ(map.count, 64u);
  layoutBricks(map, map.count);
  EXPECT_EQ(map.capacity(), 64u);
  expectUniquePlaces(map);
  uint64_t version = map.version;
  // A small triangle elsewhere: one more brick than the room, so the pool grows by a quarter and is laid out again.
  markTriangle(map, {0.1f, 0.1f, 0.1f}, {0.12f, 0.1f, 0.1f}, {0.1f, 0.12f, 0.1f});
  EXPECT_EQ(map.count, 65u);
  EXPECT_TRUE(appendBricks(map));
  EXPECT_GE(map.capacity(), 65u + 65u / 4);
  EXPECT_EQ(map.growths, 1u);
  EXPECT_GT(map.version, version);
  expectUniquePlaces(map);
  // Another within the room: appended after the others, the places already given stay.
  std::vector<uint32_t> before = map.pages;
  markTriangle(map, {0.5f, 0.5f, 0.5f}, {0.52f, 0.5f, 0.5f}, {0.5f, 0.52f, 0.5f});
  EXPECT_FALSE(appendBricks(map));
  expectUniquePlaces(map);
  for (size_t i = 0; i < before.size(); ++i) {
    if (before[i] != 0u) {
      EXPECT_EQ(map.pages[i], before[i]);
    }
  }
}

TEST(VoxelBricks, AThinShellNeedsAFractionOfTheDenseVolume) {
  // A closed box room of six faces filling a 256^3 volume (the built-in rooms' shape): its walls occupy the bricks of
  // the volume's outer layer, 6 * 32^2 - 12 * 32 + 8 = 5,768 of 32,768 (17.6 %); with the neighbours' margin of a
  // voxel, the same (the walls lie a voxel inside the volume's faces, as the fitted margin places them).
  const int resolution = 256;
  const float voxelSize = 1.0f / 256.0f;
  float lo = voxelSize * 1.5f, hi = 1.0f - voxelSize * 1.5f;
  glm::vec3 c[8];
  for (int i = 0; i < 8; ++i) c[i] = glm::vec3(i & 1 ? hi : lo, i & 2 ? hi : lo, i & 4 ? hi : lo);
  const int faces[6][4] = {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}};
  for (float margin : {0.05f, 1.05f}) {
    BrickMap map = makeBrickMap(resolution, glm::vec3(0.0f), voxelSize, margin);
    for (const auto& f : faces) {
      markTriangle(map, c[f[0]], c[f[1]], c[f[2]]);
      markTriangle(map, c[f[0]], c[f[2]], c[f[3]]);
    }
    EXPECT_EQ(map.count, 5768u);
    EXPECT_NEAR(static_cast<double>(map.count) / static_cast<double>(map.brickCount()), 0.176, 0.001);
  }
}

}  // namespace
}  // namespace lucent
