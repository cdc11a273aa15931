// Renderer settings: plain structs with defaults. Each field's key, type, range or allowed values, unit and
// documentation live in one table (settingsTable, settings.cpp), through which the JSON reader/writer, `--set
// key=value` and the viewer's panel all assign and validate, so a key means the same everywhere and its range is
// written once. The comments here say what a field does; the table says which values it takes.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "glsl/shared/types.h"

namespace lucent {

struct ShadowSettings {
  bool enabled = true;
  bool updateEveryFrame = false;  // re-render shadow maps every frame (moving lights, timing); else only on change
  int resolution = 2048;          // shadow map texels per side
  int maxShadowedLights = 8;      // lights (in scene order) that get shadow maps; the rest are unshadowed
  float pcfRadius = 1.5f;         // PCF kernel radius in texels; 0 = a single hardware-filtered tap
  float normalOffset = 1.0f;      // receiver offset along its normal, in shadow-map texels
  float slopeBias = 2.0f;         // glPolygonOffset factor while rendering the map
  float constantBias = 2.0f;      // glPolygonOffset units while rendering the map

  bool operator==(const ShadowSettings&) const = default;
};

enum class ToneMapOperator {
  none = LUCENT_TONEMAP_NONE,
  khronosPbrNeutral = LUCENT_TONEMAP_KHRONOS_PBR_NEUTRAL,
  aces = LUCENT_TONEMAP_ACES
};

struct ToneMapSettings {
  ToneMapOperator op = ToneMapOperator::khronosPbrNeutral;
  float exposure = 0.0f;  // exposure compensation in EV (stops); the HDR image is scaled by 2^EV

  bool operator==(const ToneMapSettings&) const = default;
};

// What the image shows (render.debugView); the values are the shaders' (glsl/shared/types.h), the names the table's.
enum class DebugView {
  final = LUCENT_VIEW_FINAL,
  albedo = LUCENT_VIEW_ALBEDO,
  normal = LUCENT_VIEW_NORMAL,
  roughness = LUCENT_VIEW_ROUGHNESS,
  metallic = LUCENT_VIEW_METALLIC,
  emissive = LUCENT_VIEW_EMISSIVE,
  depth = LUCENT_VIEW_DEPTH,
  shadow = LUCENT_VIEW_SHADOW,  // G-buffer and direct lighting
  indirect = LUCENT_VIEW_INDIRECT,
  indirectDiffuse = LUCENT_VIEW_INDIRECT_DIFFUSE,
  indirectSpecular = LUCENT_VIEW_INDIRECT_SPECULAR,
  ambientOcclusion = LUCENT_VIEW_AMBIENT_OCCLUSION,  // cone-traced terms
  voxelAlbedo = LUCENT_VIEW_VOXEL_ALBEDO,
  voxelNormal = LUCENT_VIEW_VOXEL_NORMAL,
  voxelEmission = LUCENT_VIEW_VOXEL_EMISSION,
  voxelRadiance = LUCENT_VIEW_VOXEL_RADIANCE,  // ray-marched voxel volumes
  lightCount = LUCENT_VIEW_LIGHT_COUNT         // lights per tile (tiled culling), as a heat map
};

enum class Voxelizer { rasterizer, compute };
enum class ConservativeMode { automatic, hardware, geometryShader, off };
enum class InjectionMethod { shadowMapScatter, voxelGather };
enum class MipFilter { none, box, gaussian };
enum class VoxelStorage { dense = LUCENT_STORAGE_DENSE, bricks = LUCENT_STORAGE_BRICKS };
enum class ConeSet { four, six, nine, sixteen };

// Voxel cone traced global illumination (engine/voxel).
struct VoxelSettings {
  bool enabled = true;
  int resolution = 128;          // voxels per side, a power of two (the table lists the sizes)
  float volumeSize = 0.0f;       // metres per side; 0 fits the scene's bounds (cubic, with a one-voxel margin)
  glm::vec3 volumeCenter{0.0f};  // world centre when volumeSize > 0
  // rasterizer: the hardware rasterizer with conservative rasterization (the OpenGL Insights method); compute: a
  // compute shader with the same exact coverage, for GPUs with little raster and fragment throughput
  Voxelizer voxelizer = Voxelizer::rasterizer;
  ConservativeMode conservative =
      ConservativeMode::automatic;  // rasterizer: automatic is hardware when present, else geometry shader
  // compute voxelizer: shared-memory slots in which a work group of 64 triangles sums its writes per voxel before
  // merging each sum with one compare-and-swap average (fewer retries where triangles share voxels); 0 writes every
  // voxel with its own compare-and-swap loops, else a power of two (512 fill the 32 KiB of shared
  // memory OpenGL guarantees a work group); -1 (automatic): 64 below 512^3, 0 at 512^3, the fastest on an H100
  // (64^3 1.65 -> 0.49 ms, 256^3 1.61 -> 1.40; at 512^3 a table costs 0.2 ms: docs/HISTORY.md)
  int groupAverageSlots = -1;
  // How the attribute volumes (albedo, normal, emission, scatter visibility) are stored: dense, every voxel; bricks,
  // only the 8^3-voxel bricks geometry touches, in a pool found through a page table (voxel/bricks.h). The same
  // values either way: the image does not change, the memory follows what the scene holds.
  VoxelStorage storage = VoxelStorage::dense;
  bool exactCoverage = true;  // with conservative rasterization, write only voxels the triangle overlaps (a
                              // triangle/box test per candidate voxel) instead of every candidate's neighbours too
  InjectionMethod injection = InjectionMethod::voxelGather;
  MipFilter mipFilter = MipFilter::none;  // pre-filter of the full-resolution radiance before mipmapping
  // Light bouncing in the volume (passes/voxel_bounce.h). feedback (default): every bounce, converging over frames:
  // each frame every voxel of one class (1 / feedbackStagger of them) gathers its diffuse cones through the last
  // frame's mipmaps, until a sweep over all classes changes the bounce light by less than feedbackTolerance (then
  // nothing runs until lights or geometry change). Without feedback: `bounces` bounces after every source, in the
  // frame the lighting changes (1: the sources' light on the first surface it reaches: direct light and emission's
  // first bounce; 0: no gather, the cones see the emitters and the injected direct light only).
  bool feedback = true;
  int feedbackStagger = 2;
  float feedbackTolerance = 1e-3f;
  int bounces = 1;
  bool revoxelizeEveryFrame = false;  // voxelize, inject and mipmap every frame (the fully dynamic frame; timing)
  // Cones keep to their side of walls thinner than their footprints (slabs up to four voxels thick): a walls pass
  // after each voxelization marks where directional texels meet or hold a slab's two faces, and each cone sample
  // reads one flag word per mip level (glsl/lib/voxel_walls.glsl). Off (default): light leaks through such walls
  // into the room behind (up to 9 % of the lit side's irradiance in the two-room test); on: none, at the price of
  // accuracy elsewhere (docs/ACCURACY.md, "Thin walls") and time (cone tracing 5x: docs/BENCHMARKS.md, "GI costs").
  // Every cone tracer uses it: deferred cone tracing, forward shading and the second bounce (program variants).
  bool thinWalls = false;

  bool operator==(const VoxelSettings&) const = default;
};

struct ConeSettings {
  bool diffuse = true;   // indirect diffuse (and ambient occlusion) from the diffuse cone set
  bool specular = true;  // indirect specular from one cone along the mirror direction
  ConeSet diffuseCones = ConeSet::six;
  float apertureScale = 1.0f;  // multiplies every cone's half-angle
  float stepFactor = 0.5f;     // march step in cone diameters; smaller is slower and more accurate
  float startOffset = 1.5f;    // cone apex offset along the normal, in voxels
  float maxDistance = 2.0f;    // longest cone, as a fraction of the volume's side; 2 > sqrt(3)
                               // reaches anywhere in the volume
  float surfaceLift = 1.0f;    // lifts diffuse-cone samples off the surface's tangent plane by this many
                               // footprints (see glsl/lib/cone_trace.glsl); 0 = the plain cone axis
  bool sceneBounds = false;    // samples beyond the scene's bounds (grown by the start offset and a voxel) keep
                               // their opacity but bring no light: the cubic volume's empty margin holds only coarse
                               // texels that blur what lies inside (both sides of a wall in one). Closes the hollow
                               // shell of assets/two_room_leak_2vox.gltf with thinWalls; off by default, as it also
                               // drops light that surfaces on the bounds give coarse samples beyond them (the dome:
                               // bias -22 -> -38 %; docs/ACCURACY.md, "Scene bounds")
  float occlusionThreshold = 0.99f;  // stop marching at this opacity; the seed's 0.999 lets colour leak
  float aoStrength = 0.0f;           // scales indirect light by 1 - aoStrength * AO; cone tracing already
                                     // accounts for occlusion, so 0 is physically consistent
  float indirectScale = 1.0f;        // multiplies indirect light; 1 is energy-correct
  int downsample = 2;  // deferred shading: cones traced for every pixel (1) or for one pixel of each 2x2 (2) or 4x4
                       // (4) block, upsampled with depth and normal weights (passes/cone_upsample.h)

  bool operator==(const ConeSettings&) const = default;
};

enum class ShadingPath { deferred, forward };
// How deferred shading fills its G-buffer. raster: a depth pre-pass, then a second raster pass sampling the
// materials in the fragment stage. visibility (default): one raster pass writing each pixel's draw and triangle, then
// the G-buffer resolved in compute, one dispatch per material over the 8x8 tiles that show it (the raster front end
// and the fragment stage are a small part of compute-first GPUs: docs/BENCHMARKS.md, "The frame").
enum class GBufferPath { raster, visibility };
// What draws the visibility buffer. hardware: the raster pipeline (visibility.frag). compute (default): a compute
// rasterizer (passes/visibility_raster.h), one pass with 64-bit atomics (two with 32-bit ones where the GL has no
// 64-bit atomics), for GPUs whose raster front end is a small part of the chip (docs/BENCHMARKS.md, "The frame").
// It needs the draw and triangle packed in 32 bits: scenes whose
// counts do not fit (or render.visibilityPacking = false) use the hardware path.
enum class VisibilityRasterizer { hardware, compute };

struct RenderSettings {
  glm::vec3 background{0.0f};                   // radiance where no surface is seen (W/sr/m^2 per channel)
  ShadingPath shading = ShadingPath::deferred;  // forward: Forward+ / clustered forward / every light, with MSAA and
                                                // alpha blending (deferred draws blended materials opaque)
  int msaa = 1;  // forward shading's samples per pixel: 1, 2, 4 or 8 (deferred ignores it)
  DebugView debugView = DebugView::final;
  int frames = 1;  // frames `lucent render` draws; >1 gives median GPU timings
  GBufferPath gbuffer =
      GBufferPath::visibility;    // deferred: a visibility buffer resolved in compute, or the raster G-buffer
  bool visibilityPacking = true;  // visibility G-buffer: draw and triangle in one 32-bit word when they fit (else 64)
  VisibilityRasterizer rasterizer = VisibilityRasterizer::compute;  // visibility G-buffer: what draws it
  bool rasterInt64 = true;  // compute rasterizer: one pass with 64-bit atomics where the GL has them
                            // (GL_NV_shader_atomic_int64), else two passes with 32-bit ones (what llvmpipe runs)
  // Camera passes (visibility buffer, depth pre-pass, G-buffer, forward) draw large meshes in chunks of neighbouring
  // triangles (render/draw_chunks.h): leave out chunks outside the view frustum, and draw nearer chunks first (the
  // depth test then rejects more hidden fragments before they are shaded). The compute rasterizer tests every
  // triangle against the frustum itself and has no draw order: these two apply to the raster passes.
  bool frustumCulling = true;
  bool frontToBack = true;
  bool depthPrepass = true;    // raster G-buffer: depth-only pass first, so the G-buffer shades each pixel once
                               // (overdraw is costly on compute-first GPUs); forward shading always has one
  int voxelViewLevel = 0;      // voxel debug views: mip level (0 = full resolution)
  int voxelViewDirection = 0;  // voxel radiance view: 0 isotropic base, 1..6 directional +X -X +Y -Y +Z -Z

  bool operator==(const RenderSettings&) const = default;
};

enum class LightCulling { bruteForce, tiled, clustered };
enum class LightAssignment { bruteForce, binned };

// Many lights (engine/lighting): random lights added to any scene, and how shading finds the lights that reach each
// pixel. culling = tiled: deferred shading culls and shades in one pass per tile (lists in shared memory); forward
// shading (Forward+) reads per-tile lists from the light grid. culling = clustered: both read per-cluster lists
// from the light grid (tiles of clusterTileSize pixels times clusterSlices exponential depth slices).
struct LightSettings {
  LightCulling culling = LightCulling::tiled;
  int tileSize = 16;            // tile side in pixels: 8, 16 or 32
  int tileCapacity = 512;       // lights culled per round into a tile's shared list; a tile with more takes more rounds
  bool boxTest = true;          // also test each light's sphere against the box around the tile's frustum slab
  bool depthReduction = false;  // tile depth range by a shared-memory tree reduction instead of atomics
  bool depthMask = true;        // 2.5D culling: a 32-cell mask of the depths a tile's surfaces occupy (Harada 2012)
  int clusterTileSize = 32;     // cluster side in pixels: 16, 32, 64 or 128
  int clusterSlices = 32;       // exponential depth slices between the near plane and the scene's far side
  bool clusterOccupancy = true;  // only clusters holding a visible surface take lights (off with MSAA or blending)
  LightAssignment assignment = LightAssignment::binned;  // light grid: a work group per cell testing every light,
                                                         // or binned: lights visit only the cells they may touch
                                                         // (64 a work group; past groupCellLimit, one a group)
  int groupCellLimit = 256;      // binned: lights of at most this many candidate cells share a work group, 64 at a
                                 // time; a light with more gets a work group of its own
  int listCapacity = 1 << 24;    // light grid: list entries the pool may hold (4 B each: 64 MiB); cells past it
                                 // shade with every light (counted); the pool is never larger than cells x lights
  int randomCount = 0;           // random point lights added to the scene
  int randomSeed = 1;            // their seed (the same seed gives the same lights)
  float randomRange = 0.5f;      // their range in metres (attenuation reaches 0 there)
  float randomIntensity = 0.5f;  // their intensity in candela

  bool operator==(const LightSettings&) const = default;
};

struct Settings {
  RenderSettings render;
  ShadowSettings shadow;
  ToneMapSettings tonemap;
  VoxelSettings voxel;
  ConeSettings cone;
  LightSettings lights;

  bool operator==(const Settings&) const = default;
};

// Deferred shading fills its G-buffer from the visibility buffer (VisibilityPass, MaterialBinPass,
// GBufferResolvePass run).
inline bool usesVisibilityGBuffer(const Settings& s) {
  return s.render.shading == ShadingPath::deferred && s.render.gbuffer == GBufferPath::visibility;
}

// One row of the table: a pointer into a Settings instance plus what values it takes.
struct SettingEntry {
  std::string key;                   // "group.name"
  std::string doc;                   // one line: meaning and unit
  double min = 0, max = 0;           // numbers (each component of a vec3): the closed range
  std::vector<std::string> choices;  // enums: names, indexed by the enum's value
  std::vector<int> allowed;          // integers that take only these values (ascending; min and max are the ends)
  std::variant<bool*, int*, float*, glm::vec3*> value;
};

std::vector<SettingEntry> settingsTable(Settings& settings);

// The key of the field at `field` (a member of `settings`), for messages that name a setting; throws if none.
std::string settingKey(const Settings& settings, const void* field);

// Presets: named points on the speed/accuracy trade of GI (docs/ACCURACY.md measures each on every scene).
// "balanced" is the defaults; a preset sets its keys and leaves every other setting as it was.
struct Preset {
  std::string name;
  std::string doc;
  std::vector<std::string> assignments;  // "key=value", as --set takes them
};
const std::vector<Preset>& presets();
// Applies the preset `name` (fast, balanced, accurate); throws Error naming `origin` and the known names.
void applyPreset(Settings& settings, const std::string& name, const std::string& origin = "--preset");

// Applies "key=value" (value in JSON syntax or a bare enum name). Throws Error naming `origin` and the key.
void applySetting(Settings& settings, const std::string& assignment, const std::string& origin = "--set");
// Applies a JSON document {"preset": "name", "group": {"name": value}} (the preset first, if any); throws Error
// naming `origin` and the key. Nothing is applied unless every value is valid.
void applySettingsJson(Settings& settings, const std::string& json, const std::string& origin);
void loadSettingsFile(Settings& settings, const std::string& path);
std::string settingsToJson(const Settings& settings);  // every key, grouped by struct, pretty-printed
// Checks every field against its table entry (what assigning through the table guarantees); throws Error naming
// `origin`, the key and the problem. The renderer checks what it is given.
void validateSettings(const Settings& settings, const std::string& origin);

}  // namespace lucent
