#include "render/settings.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file.h"

namespace lucent {

template <class Enum>
static int* enumPointer(Enum& value) {
  static_assert(sizeof(Enum) == sizeof(int));
  return reinterpret_cast<int*>(&value);
}

std::vector<SettingEntry> settingsTable(Settings& s) {
  return {
      {"render.background", "radiance seen where no surface is (linear RGB)", 0, 1e6, {}, &s.render.background},
      {"render.shading", "deferred, or forward (Forward+ / clustered forward; MSAA and alpha blending)", 0, 1,
       {"deferred", "forward"}, enumPointer(s.render.shading)},
      {"render.msaa", "forward shading: samples per pixel (1, 2, 4 or 8; deferred ignores it)", 1, 8, {}, &s.render.msaa},
      {"render.debugView",
       "what the image shows: the lit result, a G-buffer channel, a GI term, a voxel volume or the lights per tile",
       0,
       16,
       {"final", "albedo", "normal", "roughness", "metallic", "emissive", "depth", "shadow", "indirect",
        "indirect-diffuse", "indirect-specular", "ambient-occlusion", "voxel-albedo", "voxel-normal", "voxel-emission",
        "voxel-radiance", "light-count"},
       enumPointer(s.render.debugView)},
      {"render.voxelViewLevel",
       "voxel debug views: mip level shown (0 = full resolution)",
       0,
       9,
       {},
       &s.render.voxelViewLevel},
      {"render.voxelViewDirection",
       "voxel radiance view: 0 isotropic base, 1..6 directional volume +X -X +Y -Y +Z -Z",
       0,
       6,
       {},
       &s.render.voxelViewDirection},
      {"render.gbuffer",
       "deferred: G-buffer by a second raster pass, or a visibility buffer (draw + triangle per pixel) resolved "
       "per material in compute",
       0,
       1,
       {"raster", "visibility"},
       enumPointer(s.render.gbuffer)},
      {"render.frustumCulling",
       "camera passes leave out chunks of triangles outside the view frustum",
       0,
       1,
       {},
       &s.render.frustumCulling},
      {"render.frontToBack", "camera passes draw nearer chunks of triangles first", 0, 1, {}, &s.render.frontToBack},
      {"render.visibilityPacking",
       "visibility G-buffer: draw and triangle packed in 32 bits when the scene's counts fit (else 64 bits a pixel)",
       0,
       1,
       {},
       &s.render.visibilityPacking},
      {"render.rasterizer",
       "visibility G-buffer: drawn by the hardware rasterizer, or by a compute rasterizer (needs packed ids)",
       0,
       1,
       {"hardware", "compute"},
       enumPointer(s.render.rasterizer)},
      {"render.rasterInt64",
       "compute rasterizer: one pass with 64-bit atomics where the GL has GL_NV_shader_atomic_int64 (else two passes)",
       0,
       1,
       {},
       &s.render.rasterInt64},
      {"render.depthPrepass",
       "raster G-buffer: depth-only pass before the G-buffer so each pixel is shaded once",
       0,
       1,
       {},
       &s.render.depthPrepass},
      {"render.frames",
       "frames `lucent render` draws; GPU times are medians over them",
       1,
       10000,
       {},
       &s.render.frames},
      {"shadow.enabled", "shadow maps for directional and spot lights", 0, 1, {}, &s.shadow.enabled},
      {"shadow.updateEveryFrame",
       "re-render shadow maps every frame, not only when lights or settings change",
       0,
       1,
       {},
       &s.shadow.updateEveryFrame},
      {"shadow.maxShadowedLights",
       "lights (in scene order) that get shadow maps; later lights are unshadowed",
       0,
       64,
       {},
       &s.shadow.maxShadowedLights},
      {"shadow.resolution", "shadow map size in texels per side", 256, 8192, {}, &s.shadow.resolution},
      {"shadow.pcfRadius",
       "PCF kernel radius in texels (0: one bilinear comparison tap)",
       0,
       4,
       {},
       &s.shadow.pcfRadius},
      {"shadow.normalOffset",
       "receiver offset along its normal, in shadow-map texels",
       0,
       8,
       {},
       &s.shadow.normalOffset},
      {"shadow.slopeBias",
       "depth bias scaled by slope while rendering the map (glPolygonOffset factor)",
       0,
       16,
       {},
       &s.shadow.slopeBias},
      {"shadow.constantBias",
       "constant depth bias while rendering the map (glPolygonOffset units)",
       0,
       64,
       {},
       &s.shadow.constantBias},
      {"voxel.enabled", "voxel cone traced global illumination", 0, 1, {}, &s.voxel.enabled},
      {"voxel.resolution", "voxels per side of the volume (a power of two)", 32, 512, {}, &s.voxel.resolution},
      {"voxel.volumeSize", "volume side in metres; 0 fits the scene's bounds", 0, 1e6, {}, &s.voxel.volumeSize},
      {"voxel.volumeCenter",
       "volume centre in world metres (used when volumeSize > 0)",
       -1e6,
       1e6,
       {},
       &s.voxel.volumeCenter},
      {"voxel.voxelizer",
       "voxelization by the hardware rasterizer (conservative; see voxel.conservative) or by a compute shader "
       "(always exact coverage)",
       0,
       1,
       {"rasterizer", "compute"},
       enumPointer(s.voxel.voxelizer)},
      {"voxel.conservative",
       "conservative voxelization: hardware (GL_NV_conservative_raster), geometry-shader "
       "expansion, off, or automatic (hardware when present)",
       0,
       3,
       {"auto", "hardware", "geometry-shader", "off"},
       enumPointer(s.voxel.conservative)},
      {"voxel.groupAverageSlots",
       "compute voxelizer: shared-memory slots a work group sums its voxel writes in before merging them (0: off, "
       "-1: automatic)",
       -1,
       512,
       {},
       &s.voxel.groupAverageSlots},
      {"voxel.exactCoverage",
       "write only the voxels a triangle overlaps (exact test per conservative candidate)",
       0,
       1,
       {},
       &s.voxel.exactCoverage},
      {"voxel.injection",
       "radiance injection: scatter shadow-map texels into voxels, or gather shadow lookups per voxel",
       0,
       1,
       {"shadow-map-scatter", "voxel-gather"},
       enumPointer(s.voxel.injection)},
      {"voxel.mipFilter",
       "pre-filter of the full-resolution radiance before mipmapping (against banding)",
       0,
       2,
       {"none", "box", "gaussian"},
       enumPointer(s.voxel.mipFilter)},
      {"voxel.bounces",
       "light bounces in the volume (2: every voxel gathers once more by cone tracing)",
       1,
       2,
       {},
       &s.voxel.bounces},
      {"voxel.revoxelizeEveryFrame",
       "voxelize, inject and mipmap every frame (fully dynamic scenes; timing)",
       0,
       1,
       {},
       &s.voxel.revoxelizeEveryFrame},
      {"voxel.thinWalls",
       "keep cone samples on their side of walls up to four voxels thick (a walls pass, flag fetches per sample)",
       0,
       1,
       {},
       &s.voxel.thinWalls},
      {"cone.diffuse", "indirect diffuse light and ambient occlusion from diffuse cones", 0, 1, {}, &s.cone.diffuse},
      {"cone.specular", "indirect specular light from one cone along the mirror direction", 0, 1, {}, &s.cone.specular},
      {"cone.diffuseCones",
       "diffuse cone set (count; weights integrate the cosine lobe)",
       0,
       3,
       {"4", "6", "9", "16"},
       enumPointer(s.cone.diffuseCones)},
      {"cone.downsample",
       "deferred shading: cones traced per pixel (1) or per 2x2 (2) or 4x4 (4) block, upsampled by depth and normal",
       1,
       4,
       {},
       &s.cone.downsample},
      {"cone.apertureScale", "multiplies every cone's half-angle", 0.25, 2, {}, &s.cone.apertureScale},
      {"cone.stepFactor",
       "march step in cone diameters (smaller: slower, more accurate)",
       0.1,
       2,
       {},
       &s.cone.stepFactor},
      {"cone.startOffset", "cone apex offset along the surface normal, in voxels", 0, 8, {}, &s.cone.startOffset},
      {"cone.maxDistance", "longest cone as a fraction of the volume's side", 0.01, 2, {}, &s.cone.maxDistance},
      {"cone.surfaceLift",
       "lift diffuse-cone samples off the tangent plane by this many footprints (less self-"
       "occlusion on flat surfaces, less contact occlusion)",
       0,
       2,
       {},
       &s.cone.surfaceLift},
      {"cone.sceneBounds",
       "cone samples beyond the scene's bounds (grown by the start offset and a voxel) bring no light, only opacity",
       0,
       1,
       {},
       &s.cone.sceneBounds},
      {"cone.occlusionThreshold",
       "stop marching a cone at this opacity (0.999 in the seed design leaks colour)",
       0.5,
       1,
       {},
       &s.cone.occlusionThreshold},
      {"cone.aoStrength",
       "scale indirect light by 1 - strength * AO (0: cones already account for occlusion)",
       0,
       1,
       {},
       &s.cone.aoStrength},
      {"cone.indirectScale", "multiplies indirect light (1 is energy-correct)", 0, 16, {}, &s.cone.indirectScale},
      {"lights.culling", "how shading finds the lights of a pixel: all lights, per-tile or per-cluster lists", 0, 2,
       {"brute-force", "tiled", "clustered"}, enumPointer(s.lights.culling)},
      {"lights.tileSize", "tile side in pixels for tiled culling (8, 16 or 32)", 8, 32, {}, &s.lights.tileSize},
      {"lights.tileCapacity", "lights culled per round into a tile's shared list (more lights: more rounds)", 16, 4096,
       {}, &s.lights.tileCapacity},
      {"lights.boxTest", "also test light spheres against the box around each tile's frustum (fewer false positives)",
       0, 1, {}, &s.lights.boxTest},
      {"lights.depthMask", "2.5D culling: reject lights between a tile's surfaces (32-cell depth mask per tile; Forward+ without MSAA)", 0, 1,
       {}, &s.lights.depthMask},
      {"lights.depthReduction", "tile depth range by parallel reduction in shared memory instead of atomics", 0, 1, {},
       &s.lights.depthReduction},
      {"lights.clusterTileSize", "cluster side in pixels (16, 32, 64 or 128)", 16, 128, {}, &s.lights.clusterTileSize},
      {"lights.clusterSlices", "exponential depth slices of the clusters", 1, 128, {}, &s.lights.clusterSlices},
      {"lights.clusterOccupancy", "only clusters that hold a visible surface take lights (not with MSAA or blending)",
       0, 1, {}, &s.lights.clusterOccupancy},
      {"lights.assignment", "light grid: a work group per cell tests every light, or each light visits its cells", 0,
       1, {"brute-force", "binned"}, enumPointer(s.lights.assignment)},
      {"lights.groupCellLimit",
       "binned assignment: lights of at most this many candidate cells share a work group; more, a group each", 0,
       1024, {}, &s.lights.groupCellLimit},
      {"lights.listCapacity", "light grid: list entries in the pool (cells past it shade with every light)", 1024,
       268435456, {}, &s.lights.listCapacity},
      {"lights.randomCount", "random point lights added to the scene (seeded)", 0, 1048576, {}, &s.lights.randomCount},
      {"lights.randomSeed", "seed of the random lights", 0, 2147483647, {}, &s.lights.randomSeed},
      {"lights.randomRange", "range of each random light in metres", 0, 1e4, {}, &s.lights.randomRange},
      {"lights.randomIntensity", "intensity of each random light in candela", 0, 1e6, {}, &s.lights.randomIntensity},
      {"tonemap.operator",
       "HDR to display mapping",
       0,
       2,
       {"none", "khronos-pbr-neutral", "aces"},
       enumPointer(s.tonemap.op)},
      {"tonemap.exposure",
       "exposure compensation in EV; the HDR image is scaled by 2^EV",
       -20,
       20,
       {},
       &s.tonemap.exposure},
  };
}

namespace {

using nlohmann::json;

SettingEntry* findEntry(std::vector<SettingEntry>& table, const std::string& key, const std::string& origin) {
  for (SettingEntry& entry : table)
    if (entry.key == key) return &entry;
  std::string known;
  for (const SettingEntry& entry : table) known += (known.empty() ? "" : ", ") + entry.key;
  fail("{}: unknown setting '{}' (known: {})", origin, key, known);
}

void checkRange(const SettingEntry& entry, double value, const std::string& origin) {
  if (!std::isfinite(value) || value < entry.min || value > entry.max)
    fail("{}: {} = {} is outside [{}, {}]", origin, entry.key, value, entry.min, entry.max);
}

void assign(SettingEntry& entry, const json& value, const std::string& origin) {
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>) {
          if (!value.is_boolean()) fail("{}: {} must be true or false", origin, entry.key);
          *field = value.get<bool>();
        } else if constexpr (std::is_same_v<T, int>) {
          if (!entry.choices.empty()) {
            if (!value.is_string() && !value.is_number_integer())
              fail("{}: {} must be one of its names", origin, entry.key);
            std::string name =
                value.is_string() ? value.get<std::string>() : value.dump();  // cone sets are "4", "6"...
            for (size_t i = 0; i < entry.choices.size(); ++i)
              if (entry.choices[i] == name) {
                *field = static_cast<int>(i);
                return;
              }
            std::string names;
            for (const std::string& choice : entry.choices) names += (names.empty() ? "" : ", ") + choice;
            fail("{}: {} = '{}' is not one of: {}", origin, entry.key, name, names);
          }
          if (!value.is_number_integer()) fail("{}: {} must be an integer", origin, entry.key);
          checkRange(entry, value.get<double>(), origin);
          *field = value.get<int>();
        } else if constexpr (std::is_same_v<T, float>) {
          if (!value.is_number()) fail("{}: {} must be a number", origin, entry.key);
          checkRange(entry, value.get<double>(), origin);
          *field = value.get<float>();
        } else {
          if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
              !value[2].is_number())
            fail("{}: {} must be an array of 3 numbers", origin, entry.key);
          for (int c = 0; c < 3; ++c) checkRange(entry, value[static_cast<size_t>(c)].get<double>(), origin);
          *field = glm::vec3(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
        }
      },
      entry.value);
}

json toJson(const SettingEntry& entry) {
  return std::visit(
      [&](auto* field) -> json {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, glm::vec3>)
          return json::array({field->x, field->y, field->z});
        else if constexpr (std::is_same_v<T, int>)
          return entry.choices.empty() ? json(*field) : json(entry.choices[static_cast<size_t>(*field)]);
        else
          return json(*field);
      },
      entry.value);
}

}  // namespace

void validateSettings(const Settings& settings, const std::string& origin) {
  int resolution = settings.voxel.resolution;
  if ((resolution & (resolution - 1)) != 0) fail("{}: voxel.resolution = {} is not a power of two", origin, resolution);
  int slots = settings.voxel.groupAverageSlots;
  if (slots != 0 && slots != -1 && (slots < 64 || (slots & (slots - 1)) != 0))
    fail("{}: voxel.groupAverageSlots = {} must be -1, 0 or a power of two in [64, 512]", origin, slots);
  int tile = settings.lights.tileSize;
  if (tile != 8 && tile != 16 && tile != 32) fail("{}: lights.tileSize = {} must be 8, 16 or 32", origin, tile);
  int cluster = settings.lights.clusterTileSize;
  if (cluster != 16 && cluster != 32 && cluster != 64 && cluster != 128)
    fail("{}: lights.clusterTileSize = {} must be 16, 32, 64 or 128", origin, cluster);
  int downsample = settings.cone.downsample;
  if (downsample != 1 && downsample != 2 && downsample != 4)
    fail("{}: cone.downsample = {} must be 1, 2 or 4", origin, downsample);
  int msaa = settings.render.msaa;
  if (msaa != 1 && msaa != 2 && msaa != 4 && msaa != 8) fail("{}: render.msaa = {} must be 1, 2, 4 or 8", origin, msaa);
}

void applySetting(Settings& settings, const std::string& assignment, const std::string& origin) {
  size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0) fail("{}: '{}' is not key=value", origin, assignment);
  std::string key = assignment.substr(0, equals), text = assignment.substr(equals + 1);
  auto table = settingsTable(settings);
  SettingEntry* entry = findEntry(table, key, origin);
  json value = json::parse(text, nullptr, false);
  if (value.is_discarded()) value = json(text);  // a bare enum name
  assign(*entry, value, origin);
  validateSettings(settings, origin);
}

void applySettingsJson(Settings& settings, const std::string& text, const std::string& origin) {
  json document = json::parse(text, nullptr, false);
  if (document.is_discarded()) fail("{}: not valid JSON", origin);
  if (!document.is_object()) fail("{}: the top level must be an object of setting groups", origin);
  auto table = settingsTable(settings);
  for (const auto& [group, members] : document.items()) {
    if (!members.is_object()) fail("{}: '{}' must be an object of settings", origin, group);
    for (const auto& [name, value] : members.items())
      assign(*findEntry(table, group + "." + name, origin), value, origin);
  }
  validateSettings(settings, origin);
}

void loadSettingsFile(Settings& settings, const std::string& path) {
  applySettingsJson(settings, readFile(path), path);
}

std::string settingsToJson(const Settings& settings) {
  Settings copy = settings;
  json document = json::object();
  for (const SettingEntry& entry : settingsTable(copy)) {
    size_t dot = entry.key.find('.');
    document[entry.key.substr(0, dot)][entry.key.substr(dot + 1)] = toJson(entry);
  }
  return document.dump(2) + "\n";
}

}  // namespace lucent
