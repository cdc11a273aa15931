// GPU struct layouts shared by C++ and GLSL (std140 for FrameUniforms, std430 for the storage buffers).
#pragma once

#include "shared/lang.h"

LUCENT_BEGIN_SHARED

#define LUCENT_LIGHT_DIRECTIONAL 0
#define LUCENT_LIGHT_POINT 1
#define LUCENT_LIGHT_SPOT 2

#define LUCENT_ALPHA_OPAQUE 0
#define LUCENT_ALPHA_MASK 1
#define LUCENT_ALPHA_BLEND 2

// voxel.storage (glsl/shared/voxel.h says what bricks are)
#define LUCENT_STORAGE_DENSE 0
#define LUCENT_STORAGE_BRICKS 1

#define LUCENT_TONEMAP_NONE 0
#define LUCENT_TONEMAP_KHRONOS_PBR_NEUTRAL 1
#define LUCENT_TONEMAP_ACES 2

// Debug views of the lighting pass
#define LUCENT_VIEW_FINAL 0
#define LUCENT_VIEW_ALBEDO 1
#define LUCENT_VIEW_NORMAL 2
#define LUCENT_VIEW_ROUGHNESS 3
#define LUCENT_VIEW_METALLIC 4
#define LUCENT_VIEW_EMISSIVE 5
#define LUCENT_VIEW_DEPTH 6
#define LUCENT_VIEW_SHADOW 7
#define LUCENT_VIEW_INDIRECT 8
#define LUCENT_VIEW_INDIRECT_DIFFUSE 9
#define LUCENT_VIEW_INDIRECT_SPECULAR 10
#define LUCENT_VIEW_AMBIENT_OCCLUSION 11
#define LUCENT_VIEW_VOXEL_ALBEDO 12
#define LUCENT_VIEW_VOXEL_NORMAL 13
#define LUCENT_VIEW_VOXEL_EMISSION 14
#define LUCENT_VIEW_VOXEL_RADIANCE 15
#define LUCENT_VIEW_LIGHT_COUNT 16  // lights per tile or cluster as a heat map

// Light grid flags (LightGridUniforms::options.y)
#define LUCENT_GRID_CLUSTERS 1u     // cells are clusters (tiles x exponential depth slices); else screen tiles
#define LUCENT_GRID_DEPTH_MASK 2u   // tiles: 2.5D depth mask test
#define LUCENT_GRID_BOX_TEST 4u     // also test light spheres against each cell's view-space box
#define LUCENT_GRID_TRANSPARENT 8u  // tiles: bound only the far side (transparent surfaces lie in front)
#define LUCENT_GRID_OCCUPANCY 16u   // clusters: only clusters that hold a visible surface take lights

// Statistics of light culling: one-pass tiled deferred, and the light grid.
LUCENT_STRUCT(LightCullStats) {
  uvec4 counters;  // x tiled deferred: tiles that needed more than one round (more lights than the capacity);
                   //   light grid: cells whose list did not fit the pool (shaded with every light instead)
                   // y list entries (light grid: wanted, including those that did not fit)
                   // z largest list of one tile or cell, w tiles with a surface pixel / cells that can hold lights
};
LUCENT_SIZE_CHECK(LightCullStats, 16);

// The light grid (engine/render/light_grid.h): screen tiles (Forward+) or clusters (tiles x exponential depth
// slices), each with a compact list of the lights whose range reaches it.
LUCENT_STRUCT(LightGridUniforms) {
  uvec4 cells;    // x cells across, y cells down, z depth slices (1 for tiles), w cell side in pixels
  vec4 depth;     // depth slices (glsl/shared/light_grid.h): x near distance, y far distance, z slices / ln(far /
                  // near), w the camera's near-plane distance (perspective)
  uvec4 options;  // x list pool capacity (entries), y flags (LUCENT_GRID_*), z light count, w MSAA samples
  uvec4 assign;   // binned assignment: x the most candidate cells a light may have and still share a work group
                  // (LightSettings::groupCellLimit; a light with more gets a work group of its own), yzw unused
};
LUCENT_SIZE_CHECK(LightGridUniforms, 64);

LUCENT_STRUCT(LightGridCell) {
  vec4 planes[4];  // view-space side planes of the cell's screen rectangle (xyz normal pointing in, w offset)
  vec4 boxMin;     // xyz view-space box around the cell; w view distance (along -z) where the cell begins
  vec4 boxMax;     // xyz; w view distance where the cell ends
  uvec4 state;     // x 1 when the cell can hold lights (tiles: a surface; clusters: occupied), y 2.5D depth mask
                   // (tiles: 32 cells between the distances in boxMin.w and boxMax.w), zw unused
};
LUCENT_SIZE_CHECK(LightGridCell, 7 * 16);

LUCENT_STRUCT(FrameUniforms) {
  mat4 view;
  mat4 projection;
  mat4 viewProjection;
  mat4 inverseViewProjection;
  vec4 cameraPosition;  // perspective: xyz world position, w 0; orthographic: xyz view direction, w 1
  vec4 viewport;        // width, height, 1/width, 1/height in pixels
  uvec4 counts;         // x light count, y debug view (LUCENT_VIEW_*), z tone-map operator, w unused
  vec4 background;      // rgb radiance seen where no surface is; w 1: the environment map is seen there instead
  vec4 shadow;          // x PCF kernel radius in texels, y normal offset in texels, z 1/shadow resolution, w bias
  vec4 exposure;        // x linear exposure multiplier (2^EV), yzw unused
  vec4 indirect;        // x 1 when cone-traced indirect light is composed, y AO strength, z indirect scale, w unused
};
LUCENT_SIZE_CHECK(FrameUniforms, 4 * 64 + 7 * 16);

LUCENT_STRUCT(GpuLight) {
  vec4 positionRange;  // xyz world position; w range in metres (0 = infinite, the glTF default)
  vec4 directionType;  // xyz unit direction the light travels; w LUCENT_LIGHT_*
  vec4 color;          // rgb = colour * intensity (candela for point/spot, lux for directional); w unused
  vec4 spotShadow;     // x spot angle scale, y spot angle offset (glTF's smooth cone), z first shadow layer or -1
                       // (point lights own 6 consecutive layers: +X -X +Y -Y +Z -Z), w unused
};
LUCENT_SIZE_CHECK(GpuLight, 4 * 16);

// One layer of the shadow-map array: a light's view.
LUCENT_STRUCT(GpuShadowView) {
  mat4 viewProjection;  // world -> light clip space (reversed depth, GL_ZERO_TO_ONE)
  vec4 params;          // x world size of one texel (orthographic) or of one texel per metre of distance
                        // (perspective), y 1 for perspective, zw unused
};
LUCENT_SIZE_CHECK(GpuShadowView, 64 + 16);

LUCENT_STRUCT(GpuMaterial) {
  vec4 baseColorFactor;  // linear rgba
  vec4 emissive;         // rgb = emissiveFactor * emissiveStrength (radiance); w alpha cutoff
  vec4 params;           // x metallic, y roughness, z normal scale, w occlusion strength
  uvec4 flags;           // x alpha mode (LUCENT_ALPHA_*), y double-sided, z texture mask (bit i: slot i), w slots whose
                         // uvTransform is not the identity (bit i: slot i) and slots that read TEXCOORD_1 (bit 8 + i)
  // KHR_texture_transform per slot (the LUCENT_TEX_* units 0..4): rows 2 slot and 2 slot + 1 of the affine map from
  // the mesh's texcoord to the texture's, (row.xyz . (u, v, 1)); w unused. lib/material.glsl applies them.
  vec4 uvTransform[10];
};
LUCENT_SIZE_CHECK(GpuMaterial, 14 * 16);

LUCENT_STRUCT(GpuDraw) {
  mat4 model;         // object -> world
  mat4 normalMatrix;  // inverse-transpose of model's upper 3x3, in a mat4
  uvec4 indices;      // x material index, y first index, z base vertex (the visibility G-buffer's resolve), w unused
};
LUCENT_SIZE_CHECK(GpuDraw, 2 * 64 + 16);

// Visibility G-buffer (render.gbuffer = visibility): one per material, the 8x8 tiles that show it
// (glsl/passes/material_bins.comp) and the indirect dispatch of its resolve (gbuffer_resolve.comp).
LUCENT_STRUCT(MaterialBin) {
  uvec4 counts;    // x tiles, y first entry in the tile list, z scatter cursor, w unused
  uvec4 dispatch;  // xyz: the resolve's indirect dispatch (a work group per tile, in rows), w unused
};
LUCENT_SIZE_CHECK(MaterialBin, 2 * 16);

// Compute rasterizer (render.rasterizer = compute, glsl/passes/visibility_raster.comp): a triangle too large for
// one invocation, in window space, and the counters of one batch (the opaque draws, or one alpha-masked draw) in one
// of the two passes.
LUCENT_STRUCT(RasterTriangle) {
  vec4 v0, v1, v2;  // window x, y, reversed depth, 1/w; counter-clockwise
  vec4 uv01;        // texcoords of corners 0 and 1 (alpha-masked draws)
  uvec4 extra;  // xy corner 2's texcoord (float bits), z the packed visibility id, w 1 - the corners' alphas (RGBA8)
};
LUCENT_SIZE_CHECK(RasterTriangle, 5 * 16);

LUCENT_STRUCT(RasterCounters) {
  uvec4 counts;  // x triangles listed (wanted), y tile entries (wanted), z triangles and tiles that did not fit and
                 // drew themselves, w triangles listed for clipping
};
LUCENT_SIZE_CHECK(RasterCounters, 16);

LUCENT_END_SHARED
