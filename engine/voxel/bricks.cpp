#include "voxel/bricks.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace lucent {

bool triangleOverlapsBox(glm::dvec3 center, glm::dvec3 half, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
  glm::dvec3 v[3] = {a - center, b - center, c - center};
  glm::dvec3 e[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  auto separated = [&](glm::dvec3 axis) {
    double p0 = glm::dot(v[0], axis), p1 = glm::dot(v[1], axis), p2 = glm::dot(v[2], axis);
    double r = half.x * std::abs(axis.x) + half.y * std::abs(axis.y) + half.z * std::abs(axis.z);
    return std::min({p0, p1, p2}) > r || std::max({p0, p1, p2}) < -r;
  };
  const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& box : axes)
    for (const auto& edge : e)
      if (glm::length(glm::cross(box, edge)) > 1e-15 && separated(glm::cross(box, edge))) return false;
  for (const auto& box : axes)
    if (separated(box)) return false;
  glm::dvec3 n = glm::cross(e[0], e[1]);
  return glm::length(n) <= 1e-300 || !separated(n);
}

BrickMap makeBrickMap(int resolution, glm::vec3 volumeMin, float voxelSize, float margin) {
  LUCENT_ASSERT(resolution % LUCENT_BRICK_SIZE == 0);
  BrickMap map;
  map.bricksPerSide = resolution / LUCENT_BRICK_SIZE;
  map.volumeMin = volumeMin;
  map.voxelSize = voxelSize;
  map.margin = margin;
  map.pages.assign(static_cast<size_t>(map.bricksPerSide) * map.bricksPerSide * map.bricksPerSide, 0u);
  return map;
}

namespace {
// Marked but not placed yet: present, and a place no layout gives (every coordinate bit set).
constexpr uint32_t unplaced = LUCENT_BRICK_PRESENT | ((1u << (3 * LUCENT_BRICK_COORD_BITS)) - 1u);

uint32_t place(const BrickMap& map, uint32_t index) {
  auto x = static_cast<uint32_t>(map.poolBricks.x), y = static_cast<uint32_t>(map.poolBricks.y);
  return LUCENT_BRICK_PRESENT | (index % x) | (((index / x) % y) << LUCENT_BRICK_COORD_BITS) |
         ((index / (x * y)) << (2 * LUCENT_BRICK_COORD_BITS));
}
}  // namespace

uint32_t markTriangle(BrickMap& map, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // In brick units: the triangle against each brick of its bounds, grown by the margin.
  double brick = static_cast<double>(map.voxelSize) * LUCENT_BRICK_SIZE;
  glm::dvec3 origin(map.volumeMin);
  glm::dvec3 p[3] = {(glm::dvec3(a) - origin) / brick, (glm::dvec3(b) - origin) / brick,
                     (glm::dvec3(c) - origin) / brick};
  double grow = static_cast<double>(map.margin) / LUCENT_BRICK_SIZE;
  glm::dvec3 lo = glm::min(p[0], glm::min(p[1], p[2])) - grow, hi = glm::max(p[0], glm::max(p[1], p[2])) + grow;
  int n = map.bricksPerSide;
  if (!(glm::all(glm::lessThan(lo, glm::dvec3(n))) && glm::all(glm::greaterThan(hi, glm::dvec3(0.0))))) return 0;
  glm::ivec3 first = glm::clamp(glm::ivec3(glm::floor(lo)), 0, n - 1);
  glm::ivec3 last = glm::clamp(glm::ivec3(glm::floor(hi)), 0, n - 1);
  glm::dvec3 half(0.5 + grow);
  uint32_t added = 0;
  for (int z = first.z; z <= last.z; ++z)
    for (int y = first.y; y <= last.y; ++y)
      for (int x = first.x; x <= last.x; ++x) {
        uint32_t& page = map.pages[static_cast<size_t>(x) + static_cast<size_t>(n) * (y + static_cast<size_t>(n) * z)];
        if (page != 0u) continue;
        bool single = first == last;  // the triangle's grown bounds lie in this brick: it overlaps
        if (!single && !triangleOverlapsBox(glm::dvec3(x, y, z) + 0.5, half, p[0], p[1], p[2])) continue;
        page = unplaced;
        ++added;
      }
  map.count += added;
  if (added != 0) ++map.version;
  return added;
}

void layoutBricks(BrickMap& map, uint32_t room, int cell) {
  room = std::max({room, map.count, 1u});
  // Square layers of bricks, no deeper than 2048 texels (OpenGL's least GL_MAX_3D_TEXTURE_SIZE), each as small as
  // that allows: unused are only the last layer's places past the room, fewer than one layer's.
  auto most = static_cast<uint64_t>(std::min(2048 / cell, (1 << LUCENT_BRICK_COORD_BITS) - 1));
  auto side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(room) / static_cast<double>(most)) - 1e-9));
  side = std::max(side, 1);
  while (static_cast<uint64_t>(side) * static_cast<uint64_t>(side) * most < room) ++side;
  auto layers = static_cast<int>((room + static_cast<uint32_t>(side * side) - 1) / static_cast<uint32_t>(side * side));
  if (side >= (1 << LUCENT_BRICK_COORD_BITS))
    fail("a brick pool of {} bricks needs more than {} bricks per side", room, (1 << LUCENT_BRICK_COORD_BITS) - 1);
  map.poolBricks = glm::ivec3(side, side, layers);
  uint32_t index = 0;
  for (uint32_t& page : map.pages)
    if (page != 0u) page = place(map, index++);
  ++map.version;
}

std::vector<uint32_t> brickList(const BrickMap& map) {
  std::vector<uint32_t> list(map.capacity(), LUCENT_BRICK_UNUSED);
  auto n = static_cast<uint32_t>(map.bricksPerSide);
  uint32_t mask = (1u << LUCENT_BRICK_COORD_BITS) - 1u;
  for (uint32_t i = 0; i < map.pages.size(); ++i) {
    uint32_t page = map.pages[i];
    if (page == 0u || page == unplaced) continue;
    uint32_t x = page & mask, y = (page >> LUCENT_BRICK_COORD_BITS) & mask,
             z = (page >> (2 * LUCENT_BRICK_COORD_BITS)) & mask;
    uint32_t place = x + static_cast<uint32_t>(map.poolBricks.x) * (y + static_cast<uint32_t>(map.poolBricks.y) * z);
    list[place] =
        (i % n) | (((i / n) % n) << LUCENT_BRICK_COORD_BITS) | ((i / (n * n)) << (2 * LUCENT_BRICK_COORD_BITS));
  }
  return list;
}

BrickMap coarserBricks(const BrickMap& finer, uint32_t room) {
  BrickMap map;
  map.bricksPerSide = std::max(finer.bricksPerSide / 2, 1);
  map.volumeMin = finer.volumeMin;
  map.voxelSize = finer.voxelSize;
  map.margin = finer.margin;
  map.pages.assign(static_cast<size_t>(map.bricksPerSide) * map.bricksPerSide * map.bricksPerSide, 0u);
  auto n = static_cast<size_t>(finer.bricksPerSide), m = static_cast<size_t>(map.bricksPerSide);
  for (size_t z = 0; z < n; ++z)
    for (size_t y = 0; y < n; ++y)
      for (size_t x = 0; x < n; ++x) {
        if (finer.pages[x + n * (y + n * z)] == 0u) continue;
        uint32_t& page = map.pages[x / 2 + m * (y / 2 + m * (z / 2))];
        if (page == 0u) page = unplaced, ++map.count;
      }
  layoutBricks(map, room);
  return map;
}

bool appendBricks(BrickMap& map) {
  if (map.count > map.capacity()) {
    layoutBricks(map, map.count + map.count / 4);
    ++map.growths;
    return true;
  }
  // Placed bricks hold indices below the count of those placed; the new ones follow them.
  uint32_t placed = 0;
  for (uint32_t page : map.pages) placed += page != 0u && page != unplaced;
  for (uint32_t& page : map.pages)
    if (page == unplaced) page = place(map, placed++);
  return false;
}

}  // namespace lucent
