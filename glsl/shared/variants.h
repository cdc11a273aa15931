// Program variants: the preprocessor symbols a program may be built with. GLSL tests them (#ifdef LUCENT_THIN_WALLS,
// or reads a valued one's number); C++ names them only through the constants below, so a misspelt variant fails the
// build. gl::Program refuses a variant that none of the program's stages mentions, and tests/gpu/shader_test.cpp
// checks that every LUCENT_ symbol a shader's #if tests is one of these or a constant of glsl/shared.
#pragma once

#ifdef __cplusplus
namespace lucent::variant {

// A symbol defined without a value (#define NAME) or with a number (#define NAME 16).
struct Flag {
  const char* name;
};
struct Valued {
  const char* name;
};

inline constexpr Flag alphaMasked{"LUCENT_ALPHA_MASKED"};      // depth pre-pass, visibility: alpha-tested draws
inline constexpr Flag coneGBuffer{"LUCENT_CONE_GBUFFER"};      // gbuffer.frag: forward shading's cone g-buffer
inline constexpr Flag coneSkipBase{"LUCENT_CONE_SKIP_BASE"};   // cone tracing from voxels: directional levels only
inline constexpr Flag thinWalls{"LUCENT_THIN_WALLS"};          // cone tracing reads the wall flags (voxel.thinWalls)
inline constexpr Flag forward{"LUCENT_FORWARD"};               // gbuffer.vert feeding forward.frag
inline constexpr Flag forwardGi{"LUCENT_FORWARD_GI"};          // forward shading with cone-traced light
inline constexpr Flag lightGrid{"LUCENT_LIGHT_GRID"};          // shading reads per-cell lists of the light grid
inline constexpr Flag tiled{"LUCENT_TILED"};                   // deferred lighting culls lights per tile
inline constexpr Valued tileSize{"LUCENT_TILE_SIZE"};          // pixels per tile side
inline constexpr Valued tileCapacity{"LUCENT_TILE_CAPACITY"};  // lights per culling round of a tile
inline constexpr Valued msaaSamples{"LUCENT_MSAA_SAMPLES"};    // samples of the depth a light-grid pass reads
inline constexpr Valued scanPhase{"LUCENT_SCAN_PHASE"};        // light grid prefix sum: 0 blocks, 1 offsets, 2 add
inline constexpr Flag assignBinned{"LUCENT_ASSIGN_BINNED"};    // light assignment: lights visit their cells
inline constexpr Flag assignLarge{"LUCENT_ASSIGN_LARGE"};      // light assignment: a work group per large light
inline constexpr Flag phaseFill{"LUCENT_PHASE_FILL"};          // light assignment: fill (else count)
inline constexpr Flag binsCount{"LUCENT_BINS_COUNT"};          // material bins: the three phases
inline constexpr Flag binsOffsets{"LUCENT_BINS_OFFSETS"};
inline constexpr Flag binsScatter{"LUCENT_BINS_SCATTER"};
inline constexpr Flag rasterInt64{"LUCENT_RASTER_INT64"};  // compute rasterizer: 64-bit atomics, one pass
inline constexpr Flag rasterClip{"LUCENT_RASTER_CLIP"};    // compute rasterizer stages (setup without any)
inline constexpr Flag rasterExpand{"LUCENT_RASTER_EXPAND"};
inline constexpr Flag rasterTiles{"LUCENT_RASTER_TILES"};
inline constexpr Flag rasterResolve{"LUCENT_RASTER_RESOLVE"};
inline constexpr Flag mipEmission{"LUCENT_MIP_EMISSION"};   // mip base: from the voxels' emission alone
inline constexpr Flag mipFromPool{"LUCENT_MIP_FROM_POOL"};  // mip levels: the first, from level 0's brick pools
// voxel.storage = bricks: the directional level 0 in brick pools (cone tracers, the debug view, the mip base). A
// variant, not a uniform branch: llvmpipe runs both sides of a branch, so dense programs must not hold this code.
inline constexpr Flag directionalBricks{"LUCENT_DIRECTIONAL_BRICKS"};
inline constexpr Flag wallsBase{"LUCENT_WALLS_BASE"};          // walls pass: level 0 from the voxels
inline constexpr Flag wallsFlags{"LUCENT_WALLS_FLAGS"};        // walls pass: the flags of a level
inline constexpr Flag voxelizeLarge{"LUCENT_VOXELIZE_LARGE"};  // compute voxelizer: a work group per large triangle
inline constexpr Valued voxelGroupSlots{"LUCENT_VOXEL_GROUP_SLOTS"};  // compute voxelizer: shared-memory slots

}  // namespace lucent::variant
#endif
