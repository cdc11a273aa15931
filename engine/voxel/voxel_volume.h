// The voxel volume of cone-traced GI: where it lies, what the scene needs of it, and its counters. Its textures are
// frame-graph resources (passes/resources.h), created by the passes that fill them, and only what the scene and the
// settings need: no emission volume without emissive materials, no visibility volume unless scatter injection is
// used, no filtered copy without a mip filter, no walls without voxel.thinWalls.
//   albedo, normal, emission  r32ui (RGBA8 + count)   4 B/voxel each, full resolution      (voxelize.h)
//   visibility                r32ui (a bit per light) 4 B/voxel, full resolution           (inject.h)
//     (voxel.storage = bricks: these, the radiance and the bounce light hold only the occupied bricks, plus a page
//      table of 4 B per brick; voxel/bricks.h)
//   radiance (+ filtered)     RGBA16F                 8 B/voxel, full resolution           (inject.h, voxel_mip.h)
//   directional x 6           RGBA16F                 8 B/voxel at half resolution + mips  (voxel_mip.h)
//   walls, wall flags         RG32UI x 2              8 + 8 B/voxel at half resolution + mips (voxel_walls.h)
//   bounce light              R11F_G11F_B10F          4 B/voxel, full resolution           (voxel_bounce.h)
#pragma once

#include <cstdint>
#include <glm/glm.hpp>

#include "gl/resources.h"
#include "glsl/shared/voxel.h"
#include "passes/resources.h"
#include "render/gpu_scene.h"
#include "render/settings.h"
#include "voxel/bricks.h"

namespace lucent {

class FrameResources;
struct Frame;

struct VoxelCounters {
  uint64_t voxelizations = 0, partialVoxelizations = 0, injections = 0, mipBuilds = 0, coneTraces = 0;
  uint64_t drawsVoxelized = 0;  // draws sent through the voxelizer, full and partial passes together
};

struct VoxelVolume {
  // Placement (placeVoxelVolume): fixed while the settings that set it stay.
  int resolution = 0;
  glm::vec3 min{0.0f};
  float size = 0.0f;       // metres per side
  float voxelSize = 0.0f;  // metres
  int directionalLevels = 0;
  int conservativeMode = LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
  float emissionScale = 1.0f;  // the emission volume stores radiance / emissionScale
  bool hasEmission = false;
  int storage = LUCENT_STORAGE_DENSE;
  BrickMap bricks;  // storage = bricks: which bricks hold geometry, and where in the pool (updateVoxelBricks)
  BrickMap directionalBricks;    // the directional volumes' level 0 in bricks of 16^3 voxels, from `bricks`
  uint64_t directionalFrom = 0;  // the version of `bricks` it was made from

  gl::Texture dummy;               // 1^3 r32ui bound where an optional volume is absent
  gl::Sampler trilinear, nearest;  // nearest: integer volumes (a linear filter leaves them incomplete)
  gl::Buffer uniforms, stats;
  gl::Buffer noBrickList;  // bound for the brick list in dense storage (never read there)

  // Dynamic nodes moved: clear these voxels (inclusive min, exclusive max) and voxelize again only what overlaps them.
  bool regionPending = false;
  glm::ivec3 regionMin{0}, regionMax{0};
  VoxelCounters counters;
  // Bounce feedback (passes/voxel_bounce.h): false while it converges, true once a sweep changed the bounce light by
  // less than voxel.feedbackTolerance; `feedbackGathers` counts the gathers since lights or geometry last changed.
  bool feedbackSettled = false;
  int feedbackGathers = 0;
  double lastSweepChange = 0;  // the relative change of the last complete sweep (statistics read so far)
};

// The volume's samplers, uniform and statistics buffers, and its placement for `settings`.
VoxelVolume createVoxelVolume(const Scene& scene, const Settings& settings);
// Places the volume for `settings` (resolution, size and centre, or fitted to the scene's bounds) and picks the
// conservative mode; throws Error when the settings ask for what this GL cannot do (hardware conservative
// rasterization without GL_NV_conservative_raster).
void placeVoxelVolume(VoxelVolume& volume, const Scene& scene, const Settings& settings);
// storage = bricks: finds the bricks the scene's draws (at their current transforms) occupy, when the placement or
// the voxelizer's settings changed since it last did.
void updateVoxelBricks(VoxelVolume& volume, const GpuScene& scene, const Settings& settings);
// storage = bricks: marks the bricks a moved node's draws now occupy; true when the pool must grow.
bool markMovedBricks(VoxelVolume& volume, const GpuScene& scene, int node);
// A full-resolution volume of `format` (its name for the label): the whole volume, or a brick pool. Every one but the
// filtered radiance copy (which stays dense: its blur reaches bricks no geometry occupies).
ResourceDesc voxelVolumeDesc(const VoxelVolume& volume, const char* what, GLenum format, const char* formatName);
// Whether cone tracing and the mipmaps read the radiance volume from a brick pool (bricks storage, no mip filter).
bool tracedRadianceInBricks(const VoxelVolume& volume, const Settings& settings);
// Dispatches a pass over every voxel (voxelOfInvocation, glsl/lib/voxel_bricks.glsl): the whole volume in groups of
// LUCENT_VOXEL_GROUP^3, or with bricks LUCENT_BRICK_GROUPS groups for each place of the pool (a 2D grid of groups).
void dispatchVoxels(const VoxelVolume& volume);
// Binds the page table and brick list (bricks storage) or stand-ins (LUCENT_TEX_VOXEL_BRICKS,
// LUCENT_SSBO_VOXEL_BRICK_LIST).
void bindVoxelBricks(const Frame& frame);
// Uploads VoxelUniforms for this frame and binds them.
void updateVoxelUniforms(VoxelVolume& volume, const Settings& settings, const GpuScene& scene, uint32_t lightCount);

// Work groups along one side for a voxel compute pass over `size` texels (LUCENT_VOXEL_GROUP per group and side).
inline GLuint voxelGroups(int size) {
  return (static_cast<GLuint>(size > 1 ? size : 1) + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP;
}

// The radiance volume cone tracing reads: the filtered copy when voxel.mipFilter makes one.
Res traceRadiance(const Settings& settings);
// Binds the traced radiance volume and the six directional volumes with the trilinear sampler, the wall flags (or
// the dummy volume) with the nearest one, and the page table (bindVoxelBricks).
void bindVoxelTextures(const Frame& frame);

}  // namespace lucent
