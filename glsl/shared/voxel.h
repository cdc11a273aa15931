// Voxel cone tracing: layouts and limits shared by C++ and GLSL.
#pragma once

#include "shared/lang.h"
#include "shared/types.h"

LUCENT_BEGIN_SHARED

#define LUCENT_MAX_DIFFUSE_CONES 16
// Upper bound on compare-and-swap retries per fragment and attribute: a voxel hit by more fragments than this in one
// pass can lose some, counted in VoxelStats.droppedFragments, but never hangs the GPU.
#define LUCENT_VOXEL_MAX_CAS_ITERATIONS 1024
#define LUCENT_VOXEL_MAX_SCATTER_LIGHTS 32  // visibility bits per voxel for shadow-map scatter injection

#define LUCENT_CONSERVATIVE_OFF 0
#define LUCENT_CONSERVATIVE_GEOMETRY_SHADER 1
#define LUCENT_CONSERVATIVE_HARDWARE 2

#define LUCENT_INJECT_SCATTER 0
#define LUCENT_INJECT_GATHER 1

// Thin walls (voxel.thinWalls; glsl/lib/voxel_walls.glsl says what the flags mean). A voxel is a wall along an axis
// when its surface blocks at least this fraction of the voxel's rays along it (from its averaged normal).
#define LUCENT_WALL_THRESHOLD 0.5
#define LUCENT_WALL_PLANE_STEPS 256  // a straddled texel's wall plane: (q + 0.5) / 256 of the texel, q in 8 bits

// Voxel storage (voxel.storage, LUCENT_STORAGE_* in shared/types.h). dense: every voxel of the attribute volumes is
// stored. bricks: the volume is cut into bricks of LUCENT_BRICK_SIZE^3 voxels and only the bricks geometry touches
// are stored, in a pool texture; a page table (r32ui, one texel per brick) holds 0 for an empty brick, else
// LUCENT_BRICK_PRESENT | x | y << 10 | z << 20, the brick's place in the pool in bricks (voxel/bricks.h). An empty
// brick reads as empty voxels.
#define LUCENT_BRICK_SHIFT 3
#define LUCENT_BRICK_SIZE 8
#define LUCENT_BRICK_PRESENT 0x80000000u
#define LUCENT_BRICK_COORD_BITS 10       // pool bricks per side: at most 1024
#define LUCENT_BRICK_UNUSED 0xffffffffu  // a pool place no brick holds (the brick list)
// The directional volumes' level 0 in bricks: a brick of 8^3 texels (16^3 voxels: 2^3 voxel bricks) is stored in a
// cell of 10^3, its texels and a one-texel apron of its neighbours' (the volume's edge texels repeated at its edge),
// so the hardware filters trilinearly inside one cell; the page table has the same encoding, one texel per brick.
#define LUCENT_DIRECTIONAL_BRICK 8
#define LUCENT_DIRECTIONAL_CELL 10
// Work groups per cell when the directional level 0 is built over its brick list: ceil(10 / 4)^3
#define LUCENT_CELL_GROUP_SIDE ((LUCENT_DIRECTIONAL_CELL + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP)
#define LUCENT_CELL_GROUPS (LUCENT_CELL_GROUP_SIDE * LUCENT_CELL_GROUP_SIDE * LUCENT_CELL_GROUP_SIDE)

#define LUCENT_VOXEL_GROUP 4  // 4x4x4 threads per group in voxel compute passes
// Work groups per brick when a voxel pass runs over the brick list (voxel.storage = bricks)
#define LUCENT_BRICK_GROUP_SIDE (LUCENT_BRICK_SIZE / LUCENT_VOXEL_GROUP)
#define LUCENT_BRICK_GROUPS (LUCENT_BRICK_GROUP_SIDE * LUCENT_BRICK_GROUP_SIDE * LUCENT_BRICK_GROUP_SIDE)
#define LUCENT_SCATTER_GROUP 16  // 16x16 shadow-map texels per group
#define LUCENT_CONE_GROUP 8      // 8x8 pixels per group in cone tracing
// Bounce feedback's convergence statistics: per slot (work groups spread over them, so their float additions do not
// all contend for one word) the summed luminance change of the voxels' bounce light and its summed new value.
#define LUCENT_BOUNCE_STAT_SLOTS 256

LUCENT_STRUCT(VoxelUniforms) {
  vec4 volumeMin;  // xyz world position of the volume's min corner, w voxel size in metres
  vec4 volume;     // x resolution (voxels per side), y 1/resolution, z volume size in metres, w directional mip levels
  uvec4 modes;     // x conservative mode (LUCENT_CONSERVATIVE_*), y injection (LUCENT_INJECT_*), z emission volume
                   // present, w light count
  vec4 emission;   // x scale: emission volume stores radiance / scale in RGBA8 (scale = the scene's largest emission),
                   // y 1: cones that leave the volume see the environment map (LUCENT_TEX_ENVIRONMENT), not sky.rgb;
                   // zw unused
  vec4 cone;       // x start offset (voxels), y step factor, z max distance (m), w occlusion threshold
  vec4 coneShape;  // x diffuse half-angle tangent, y specular aperture scale, z diffuse cone count, w AO strength
  uvec4 toggles;   // x diffuse, y specular, z debug mip level, w debug direction (0 = isotropic base, 1..6 = +X..-Z)
  vec4 sky;        // rgb radiance that cones see when they leave the volume unoccluded; w surface lift
  uvec4 voxelization;  // x 1: keep only candidate voxels the triangle truly overlaps (exact coverage); y 1: injection
                       // adds each voxel's stored bounce light (voxel.feedback); z storage (LUCENT_STORAGE_*);
                       // w 1: the traced radiance is in bricks (lib/voxel_bricks.glsl)
  vec4 sceneMin;       // xyz volume coordinates ([0, 1]) of the box beyond which cone samples bring no light
                       // (cone.sceneBounds: the scene's bounds; else the volume), w unused
  vec4 sceneMax;       // xyz its max corner, w unused
  vec4 coneDirections[LUCENT_MAX_DIFFUSE_CONES];  // xyz tangent-space axis (z = normal), w weight; weights sum to pi
};
LUCENT_SIZE_CHECK(VoxelUniforms, 11 * 16 + LUCENT_MAX_DIFFUSE_CONES * 16);

LUCENT_STRUCT(VoxelStats) {
  uvec4 counters;  // x dropped fragments (CAS retries exhausted), y voxel writes that found no brick (bricks
                   // storage: the page table misses a voxel geometry reaches, a bug), z scatter texels that hit a
                   // voxel; w unused (free for instrumenting a shader: `lucent render` prints them when non-zero)
};
LUCENT_SIZE_CHECK(VoxelStats, 16);

LUCENT_END_SHARED
