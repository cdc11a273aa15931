// Brick storage of the voxel attribute volumes (voxel.storage = bricks): the volume is cut into bricks of
// LUCENT_BRICK_SIZE^3 voxels, and only the bricks that geometry can write are stored, side by side in a pool
// texture; a page table with one r32ui texel per brick says where each lies (glsl/shared/voxel.h has the encoding,
// glsl/lib/voxel_bricks.glsl reads it). Which bricks those are is decided on the CPU from the triangles, before
// anything is allocated, so the pool has exactly the bricks the scene needs: a brick is occupied when a triangle
// overlaps it grown by `margin` voxels (the voxelizers' reach: one voxel past a triangle without exact coverage).
// Bricks are never given back while the volume stays where it is: a node that moves adds the bricks it enters (the
// pool grows, and everything is voxelized again, when they do not fit) and keeps those it left.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "glsl/shared/voxel.h"

namespace lucent {

struct BrickMap {
  int bricksPerSide = 0;
  glm::vec3 volumeMin{0.0f};
  float voxelSize = 0.0f;
  float margin = 0.0f;          // voxels a brick is grown by before it is tested against a triangle
  std::vector<uint32_t> pages;  // x + n (y + n z): 0 empty, else LUCENT_BRICK_PRESENT | its place in the pool
  uint32_t count = 0;           // occupied bricks
  glm::ivec3 poolBricks{1};     // the pool's extent in bricks: room for poolBricks.x * .y * .z
  uint64_t version = 0;         // changes whenever pages do (the renderer uploads the table then)
  uint64_t growths = 0;         // times the pool outgrew its room and was laid out again

  uint32_t capacity() const { return static_cast<uint32_t>(poolBricks.x * poolBricks.y * poolBricks.z); }
  size_t brickCount() const { return pages.size(); }
};

// An empty map for a volume of `resolution` voxels per side (a multiple of LUCENT_BRICK_SIZE) at `volumeMin`.
BrickMap makeBrickMap(int resolution, glm::vec3 volumeMin, float voxelSize, float margin);
// Marks the bricks the triangle (world space) overlaps; returns how many were new. Their pool places are assigned
// by layoutBricks, or appended while they fit (appendBricks).
uint32_t markTriangle(BrickMap& map, glm::vec3 a, glm::vec3 b, glm::vec3 c);
// Gives every occupied brick its place in a pool with room for at least `room` bricks (at least the count), laid out
// in brick order; a brick takes `cell` texels a side in the pool.
void layoutBricks(BrickMap& map, uint32_t room, int cell = LUCENT_BRICK_SIZE);
// Gives the bricks marked since the last layout places after the others; lays everything out again with a quarter
// more room when they do not fit. Returns true when it did that (the pool and its contents must be made again).
bool appendBricks(BrickMap& map);

// Per pool place, the brick it holds (x | y << 10 | z << 20, in bricks), or LUCENT_BRICK_UNUSED: what passes over
// every voxel run over (voxelOfInvocation, glsl/lib/voxel_bricks.glsl).
std::vector<uint32_t> brickList(const BrickMap& map);

// The bricks of a coarser level (voxel.storage = bricks keeps the directional volumes' level 0 in bricks of 8^3
// texels, 16^3 voxels): one for every 2^3 of `finer`, occupied when any of them is, laid out with room for at least
// `room`.
BrickMap coarserBricks(const BrickMap& finer, uint32_t room);

// Triangle / axis-aligned box overlap by the separating axis theorem (Akenine-Moller, "Fast 3D Triangle-Box
// Overlap Testing", 2001): the box's 3 normals, the triangle's normal and the 9 cross products of their edges.
bool triangleOverlapsBox(glm::dvec3 center, glm::dvec3 half, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c);

}  // namespace lucent
