// The voxel volumes of cone-traced GI and what is known to be up to date in them. Only what the scene needs is
// allocated: no emission volume without emissive materials, no visibility volume unless scatter injection is used,
// no filtered copy without a mip filter.
//   albedo, normal, emission  r32ui (RGBA8 + count)   4 B/voxel each, full resolution
//   visibility                r32ui (a bit per light) 4 B/voxel, full resolution
//   radiance (+ filtered)     RGBA16F                 8 B/voxel, full resolution
//   directional x 6           RGBA16F                 8 B/voxel at half resolution, full mip chains
//   walls, wall flags         RG32UI x 2              8 + 8 B/voxel at half resolution, full mip chains (thinWalls)
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gl/resources.h"
#include "glsl/shared/voxel.h"
#include "render/settings.h"
#include "scene/scene.h"

namespace lucent {

struct VoxelCounters {
  uint64_t voxelizations = 0, partialVoxelizations = 0, injections = 0, mipBuilds = 0, coneTraces = 0;
  uint64_t drawsVoxelized = 0;  // draws sent through the voxelizer, full and partial passes together
};

struct VoxelVolume {
  int resolution = 0;
  glm::vec3 min{0.0f};
  float size = 0.0f;       // metres per side
  float voxelSize = 0.0f;  // metres
  int conservativeMode = LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
  InjectionMethod injection = InjectionMethod::voxelGather;
  MipFilter mipFilter = MipFilter::none;
  float emissionScale = 1.0f;  // the emission volume stores radiance / emissionScale
  bool hasEmission = false;

  gl::Texture albedo, normal, emission, visibility, radiance, filtered;
  std::array<gl::Texture, 6> directional;  // +X -X +Y -Y +Z -Z
  int directionalLevels = 0;
  gl::Texture walls, wallFlags;  // voxel.thinWalls: glsl/lib/voxel_walls.glsl, sizes and levels as directional
  gl::Texture dummy;  // 1^3 r32ui bound where an optional volume is absent
  gl::Sampler trilinear, nearest;  // nearest: integer volumes (a linear filter leaves them incomplete)
  gl::Buffer uniforms, stats;
  gl::Buffer largeTriangles;  // compute voxelizer only: per draw, the indirect dispatch and count of its large
                              // triangles, then their indices (a region per draw)

  bool geometryValid = false;  // false: voxelize everything before the next injection
  // Dynamic nodes moved: clear these voxels (inclusive min, exclusive max) and voxelize again only what overlaps them.
  bool regionPending = false;
  glm::ivec3 regionMin{0}, regionMax{0};
  bool lightingValid = false;  // false: inject and rebuild mips this frame
  bool wallsValid = false;     // false: rebuild the walls and wall flags (thinWalls) before the next cone tracing
  VoxelCounters counters;

  const gl::Texture& traceRadiance() const { return filtered ? filtered : radiance; }
  std::vector<std::pair<std::string, size_t>> memory() const;
};

// Allocates the volumes for `scene` (resolution, placement, optional volumes from `settings`). Throws Error when the
// settings ask for what this GL cannot do (hardware conservative rasterization without GL_NV_conservative_raster).
VoxelVolume createVoxelVolume(const Scene& scene, const VoxelSettings& settings);

// Work groups along one side for a voxel compute pass over `size` texels (LUCENT_VOXEL_GROUP per group and side).
inline GLuint voxelGroups(int size) {
  return (static_cast<GLuint>(size > 1 ? size : 1) + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP;
}

// Binds the radiance volume used for tracing and the six directional volumes, with the trilinear sampler.
void bindVoxelTextures(const VoxelVolume& volume);

// Whether a change from `a` to `b` needs new volumes (true) or only new uniforms.
bool voxelVolumeChanged(const VoxelSettings& a, const VoxelSettings& b);

}  // namespace lucent
