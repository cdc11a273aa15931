#include "render/settings.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file.h"

namespace lucent {

namespace {

// Row builders: a number in a closed range, an integer from a set, a flag, an enum by name.
template <class T>
SettingEntry range(std::string key, T* field, double min, double max, std::string doc) {
  return {std::move(key), std::move(doc), min, max, {}, {}, field};
}
SettingEntry oneOf(std::string key, int* field, std::vector<int> allowed, std::string doc) {
  double min = allowed.front(), max = allowed.back();
  return {std::move(key), std::move(doc), min, max, {}, std::move(allowed), field};
}
SettingEntry flag(std::string key, bool* field, std::string doc) {
  return {std::move(key), std::move(doc), 0, 1, {}, {}, field};
}
template <class Enum>
SettingEntry choice(std::string key, Enum* field, std::vector<std::string> names, std::string doc) {
  static_assert(sizeof(Enum) == sizeof(int));
  double max = static_cast<double>(names.size()) - 1;
  return {std::move(key), std::move(doc), 0, max, std::move(names), {}, reinterpret_cast<int*>(field)};
}

}  // namespace

std::vector<SettingEntry> settingsTable(Settings& s) {
  static_assert(static_cast<int>(DebugView::lightCount) == 16, "render.debugView's names follow LUCENT_VIEW_*");
  RenderSettings& r = s.render;
  ShadowSettings& sh = s.shadow;
  VoxelSettings& v = s.voxel;
  ConeSettings& c = s.cone;
  LightSettings& l = s.lights;
  return {
      range("render.background", &r.background, 0, 65504,
            "radiance seen where no surface is (linear RGB; at most 65504, the largest half float the frame holds)"),
      choice("render.shading", &r.shading, {"deferred", "forward"},
             "deferred, or forward (Forward+ / clustered forward; MSAA and alpha blending)"),
      oneOf("render.msaa", &r.msaa, {1, 2, 4, 8}, "forward shading: samples per pixel (deferred ignores it)"),
      choice("render.debugView", &r.debugView,
             {"final", "albedo", "normal", "roughness", "metallic", "emissive", "depth", "shadow", "indirect",
              "indirect-diffuse", "indirect-specular", "ambient-occlusion", "voxel-albedo", "voxel-normal",
              "voxel-emission", "voxel-radiance", "light-count"},
             "what the image shows: the lit result, a G-buffer channel, a GI term, a voxel volume or the lights per "
             "tile"),
      range("render.voxelViewLevel", &r.voxelViewLevel, 0, 9,
            "voxel debug views: mip level shown (0 = full resolution)"),
      range("render.voxelViewDirection", &r.voxelViewDirection, 0, 6,
            "voxel radiance view: 0 isotropic base, 1..6 directional volume +X -X +Y -Y +Z -Z"),
      choice("render.gbuffer", &r.gbuffer, {"raster", "visibility"},
             "deferred: G-buffer by a second raster pass, or a visibility buffer (draw + triangle per pixel) resolved "
             "per material in compute"),
      flag("render.frustumCulling", &r.frustumCulling,
           "camera passes leave out chunks of triangles outside the view frustum"),
      flag("render.frontToBack", &r.frontToBack, "camera passes draw nearer chunks of triangles first"),
      flag("render.visibilityPacking", &r.visibilityPacking,
           "visibility G-buffer: draw and triangle packed in 32 bits when the scene's counts fit (else 64 bits a "
           "pixel)"),
      choice("render.rasterizer", &r.rasterizer, {"hardware", "compute"},
             "visibility G-buffer: drawn by the hardware rasterizer, or by a compute rasterizer (needs packed ids)"),
      flag("render.rasterInt64", &r.rasterInt64,
           "compute rasterizer: one pass with 64-bit atomics where the GL has GL_NV_shader_atomic_int64 (else two "
           "passes)"),
      flag("render.depthPrepass", &r.depthPrepass,
           "raster G-buffer: depth-only pass before the G-buffer so each pixel is shaded once"),
      range("render.frames", &r.frames, 1, 10000, "frames `lucent render` draws; GPU times are medians over them"),
      flag("shadow.enabled", &sh.enabled, "shadow maps for directional and spot lights"),
      flag("shadow.updateEveryFrame", &sh.updateEveryFrame,
           "re-render shadow maps every frame, not only when lights or settings change"),
      range("shadow.maxShadowedLights", &sh.maxShadowedLights, 0, 64,
            "lights (in scene order) that get shadow maps; later lights are unshadowed"),
      range("shadow.resolution", &sh.resolution, 256, 8192, "shadow map size in texels per side"),
      range("shadow.pcfRadius", &sh.pcfRadius, 0, 4, "PCF kernel radius in texels (0: one bilinear comparison tap)"),
      range("shadow.normalOffset", &sh.normalOffset, 0, 8, "receiver offset along its normal, in shadow-map texels"),
      range("shadow.slopeBias", &sh.slopeBias, 0, 16,
            "depth bias scaled by slope while rendering the map (glPolygonOffset factor)"),
      range("shadow.constantBias", &sh.constantBias, 0, 64,
            "constant depth bias while rendering the map (glPolygonOffset units)"),
      flag("voxel.enabled", &v.enabled, "voxel cone traced global illumination"),
      oneOf("voxel.resolution", &v.resolution, {32, 64, 128, 256, 512}, "voxels per side of the volume"),
      range("voxel.volumeSize", &v.volumeSize, 0, 1e6, "volume side in metres; 0 fits the scene's bounds"),
      range("voxel.volumeCenter", &v.volumeCenter, -1e6, 1e6,
            "volume centre in world metres (used when volumeSize > 0)"),
      choice("voxel.voxelizer", &v.voxelizer, {"rasterizer", "compute"},
             "voxelization by the hardware rasterizer (conservative; see voxel.conservative) or by a compute shader "
             "(always exact coverage)"),
      choice("voxel.conservative", &v.conservative, {"auto", "hardware", "geometry-shader", "off"},
             "conservative voxelization: hardware (GL_NV_conservative_raster), geometry-shader expansion, off, or "
             "automatic (hardware when present)"),
      oneOf("voxel.groupAverageSlots", &v.groupAverageSlots, {-1, 0, 64, 128, 256, 512},
            "compute voxelizer: shared-memory slots a work group sums its voxel writes in before merging them (0: "
            "off, -1: automatic)"),
      choice("voxel.storage", &v.storage, {"dense", "bricks"},
             "attribute volumes (albedo, normal, emission, visibility): every voxel, or only the 8^3 bricks that "
             "geometry touches (a pool and a page table; same image, less memory)"),
      flag("voxel.exactCoverage", &v.exactCoverage,
           "write only the voxels a triangle overlaps (exact test per conservative candidate)"),
      choice("voxel.injection", &v.injection, {"shadow-map-scatter", "voxel-gather"},
             "radiance injection: scatter shadow-map texels into voxels, or gather shadow lookups per voxel"),
      choice("voxel.mipFilter", &v.mipFilter, {"none", "box", "gaussian"},
             "pre-filter of the full-resolution radiance before mipmapping (against banding)"),
      flag("voxel.feedback", &v.feedback,
           "every bounce of light in the volume, converging over frames (each frame's gathers feed the next)"),
      oneOf("voxel.feedbackStagger", &v.feedbackStagger, {1, 2, 4, 8},
            "feedback: voxels are split into this many classes and one class gathers per frame"),
      range("voxel.feedbackTolerance", &v.feedbackTolerance, 1e-5, 0.1,
            "feedback: stop when a sweep over all classes changes the bounce light by less than this fraction"),
      range(
          "voxel.bounces", &v.bounces, 0, 8,
          "without feedback: light bounces after every source (each a gather per voxel by cone tracing; shadow-mapped "
          "light's first is its injection; 0: the cones see emitters and injected light only)"),
      flag("voxel.revoxelizeEveryFrame", &v.revoxelizeEveryFrame,
           "voxelize, inject and mipmap every frame (fully dynamic scenes; timing)"),
      flag("voxel.thinWalls", &v.thinWalls,
           "keep cone samples on their side of walls up to four voxels thick (a walls pass, flag fetches per "
           "sample)"),
      flag("cone.diffuse", &c.diffuse, "indirect diffuse light and ambient occlusion from diffuse cones"),
      flag("cone.specular", &c.specular, "indirect specular light from one cone along the mirror direction"),
      choice("cone.diffuseCones", &c.diffuseCones, {"4", "6", "9", "16"},
             "diffuse cone set (count; weights integrate the cosine lobe)"),
      oneOf("cone.downsample", &c.downsample, {1, 2, 4},
            "deferred shading: cones traced per pixel (1) or per 2x2 (2) or 4x4 (4) block, upsampled by depth and "
            "normal"),
      range("cone.apertureScale", &c.apertureScale, 0.25, 2, "multiplies every cone's half-angle"),
      range("cone.stepFactor", &c.stepFactor, 0.1, 2, "march step in cone diameters (smaller: slower, more accurate)"),
      range("cone.startOffset", &c.startOffset, 0, 8, "cone apex offset along the surface normal, in voxels"),
      range("cone.maxDistance", &c.maxDistance, 0.01, 2, "longest cone as a fraction of the volume's side"),
      range("cone.surfaceLift", &c.surfaceLift, 0, 2,
            "lift diffuse-cone samples off the tangent plane by this many footprints (less self-occlusion on flat "
            "surfaces, less contact occlusion)"),
      flag("cone.sceneBounds", &c.sceneBounds,
           "cone samples beyond the scene's bounds (grown by the start offset and a voxel) bring no light, only "
           "opacity"),
      range("cone.occlusionThreshold", &c.occlusionThreshold, 0.5, 1,
            "stop marching a cone at this opacity (0.999 in the seed design leaks colour)"),
      range("cone.aoStrength", &c.aoStrength, 0, 1,
            "scale indirect light by 1 - strength * AO (0: cones already account for occlusion)"),
      range("cone.indirectScale", &c.indirectScale, 0, 16, "multiplies indirect light (1 is energy-correct)"),
      choice("lights.culling", &l.culling, {"brute-force", "tiled", "clustered"},
             "how shading finds the lights of a pixel: all lights, per-tile or per-cluster lists"),
      oneOf("lights.tileSize", &l.tileSize, {8, 16, 32}, "tile side in pixels for tiled culling"),
      range("lights.tileCapacity", &l.tileCapacity, 16, 4096,
            "lights culled per round into a tile's shared list (more lights: more rounds)"),
      flag("lights.boxTest", &l.boxTest,
           "also test light spheres against the box around each tile's frustum (fewer false positives)"),
      flag("lights.depthMask", &l.depthMask,
           "2.5D culling: reject lights between a tile's surfaces (32-cell depth mask per tile; Forward+ without "
           "MSAA)"),
      flag("lights.depthReduction", &l.depthReduction,
           "tile depth range by parallel reduction in shared memory instead of atomics"),
      oneOf("lights.clusterTileSize", &l.clusterTileSize, {16, 32, 64, 128}, "cluster side in pixels"),
      range("lights.clusterSlices", &l.clusterSlices, 1, 128, "exponential depth slices of the clusters"),
      flag("lights.clusterOccupancy", &l.clusterOccupancy,
           "only clusters that hold a visible surface take lights (not with MSAA or blending)"),
      choice("lights.assignment", &l.assignment, {"brute-force", "binned"},
             "light grid: a work group per cell tests every light, or each light visits its cells"),
      range("lights.groupCellLimit", &l.groupCellLimit, 0, 1024,
            "binned assignment: lights of at most this many candidate cells share a work group; more, a group each"),
      range("lights.listCapacity", &l.listCapacity, 1024, 268435456,
            "light grid: list entries in the pool (cells past it shade with every light)"),
      range("lights.randomCount", &l.randomCount, 0, 1048576, "random point lights added to the scene (seeded)"),
      range("lights.randomSeed", &l.randomSeed, 0, 2147483647, "seed of the random lights"),
      range("lights.randomRange", &l.randomRange, 0, 1e4, "range of each random light in metres"),
      range("lights.randomIntensity", &l.randomIntensity, 0, 1e6, "intensity of each random light in candela"),
      choice("tonemap.operator", &s.tonemap.op, {"none", "khronos-pbr-neutral", "aces"}, "HDR to display mapping"),
      range("tonemap.exposure", &s.tonemap.exposure, -20, 20,
            "exposure compensation in EV; the HDR image is scaled by 2^EV"),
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

std::string listText(const std::vector<int>& values) {
  std::string text;
  for (int value : values) text += (text.empty() ? "" : ", ") + std::to_string(value);
  return text;
}

// Whether `value` is one `entry` takes (its range, or its set of allowed integers); throws Error otherwise. A float
// field compares in float: its bound 0.01 is stored as 0.00999999978, which must still count as 0.01.
void check(const SettingEntry& entry, double value, const std::string& origin, bool inFloat = false) {
  double min = inFloat ? static_cast<float>(entry.min) : entry.min;
  double max = inFloat ? static_cast<float>(entry.max) : entry.max;
  if (inFloat && std::isfinite(value) && std::abs(value) < 3.4e38) value = static_cast<float>(value);
  if (!std::isfinite(value) || value < min || value > max) {
    if (!entry.allowed.empty())
      fail("{}: {} = {} is not one of: {}", origin, entry.key, value, listText(entry.allowed));
    fail("{}: {} = {} is outside [{}, {}]", origin, entry.key, value, entry.min, entry.max);
  }
  if (!entry.allowed.empty() && std::find(entry.allowed.begin(), entry.allowed.end(), value) == entry.allowed.end())
    fail("{}: {} = {} is not one of: {}", origin, entry.key, value, listText(entry.allowed));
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
          check(entry, value.get<double>(), origin);
          *field = value.get<int>();
        } else if constexpr (std::is_same_v<T, float>) {
          if (!value.is_number()) fail("{}: {} must be a number", origin, entry.key);
          check(entry, value.get<double>(), origin, true);
          *field = value.get<float>();
        } else {
          if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
              !value[2].is_number())
            fail("{}: {} must be an array of 3 numbers", origin, entry.key);
          for (int i = 0; i < 3; ++i) check(entry, value[static_cast<size_t>(i)].get<double>(), origin, true);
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
  Settings copy = settings;
  for (const SettingEntry& entry : settingsTable(copy))
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, glm::vec3>) {
            for (int i = 0; i < 3; ++i) check(entry, (*field)[i], origin, true);
          } else if constexpr (!std::is_same_v<T, bool>) {
            check(entry, static_cast<double>(*field), origin, std::is_same_v<T, float>);
          }
        },
        entry.value);
}

std::string settingKey(const Settings& settings, const void* field) {
  // The table's pointers point into `copy`: the field's offset in `settings` finds the same member there.
  Settings copy = settings;
  auto offset = reinterpret_cast<const char*>(field) - reinterpret_cast<const char*>(&settings);
  const void* target = reinterpret_cast<const char*>(&copy) + offset;
  for (const SettingEntry& entry : settingsTable(copy)) {
    bool match = std::visit([&](auto* pointer) { return static_cast<const void*>(pointer) == target; }, entry.value);
    if (match) return entry.key;
  }
  fail("internal error: no setting at offset {}", offset);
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
}

const std::vector<Preset>& presets() {
  static const std::vector<Preset> list = {
      {"fast",
       "the fewest milliseconds: 64^3 voxels, 4 diffuse cones traced per 4x4 block, coarse steps",
       {"voxel.resolution=64", "cone.diffuseCones=4", "cone.downsample=4", "cone.stepFactor=1.0",
        "voxel.feedbackStagger=8"}},
      {"balanced", "the defaults", {}},
      {"accurate",
       "the smallest error: 256^3 voxels, 16 diffuse cones traced per pixel, fine steps, every voxel "
       "gathering every frame until the bounce light changes by less than 1e-4",
       {"voxel.resolution=256", "cone.diffuseCones=16", "cone.downsample=1", "cone.stepFactor=0.25",
        "voxel.feedbackStagger=1", "voxel.feedbackTolerance=1e-4"}},
  };
  return list;
}

void applyPreset(Settings& settings, const std::string& name, const std::string& origin) {
  std::string names;
  for (const Preset& preset : presets()) names += (names.empty() ? "" : ", ") + preset.name;
  auto it = std::find_if(presets().begin(), presets().end(), [&](const Preset& p) { return p.name == name; });
  if (it == presets().end()) fail("{}: preset '{}' is not one of: {}", origin, name, names);
  // Every key some preset sets goes back to its default first, so presets replace each other (balanced after
  // accurate is the defaults again); then this preset's values.
  Settings result = settings, defaults;
  auto table = settingsTable(result);
  auto defaultTable = settingsTable(defaults);
  for (const Preset& preset : presets())
    for (const std::string& assignment : preset.assignments) {
      std::string key = assignment.substr(0, assignment.find('='));
      assign(*findEntry(table, key, origin), toJson(*findEntry(defaultTable, key, origin)), origin);
    }
  for (const std::string& assignment : it->assignments) applySetting(result, assignment, origin);
  settings = result;
}

void applySettingsJson(Settings& settings, const std::string& text, const std::string& origin) {
  json document = json::parse(text, nullptr, false);
  if (document.is_discarded()) fail("{}: not valid JSON", origin);
  if (!document.is_object()) fail("{}: the top level must be an object of setting groups", origin);
  Settings result = settings;
  if (document.contains("preset")) {
    if (!document["preset"].is_string()) fail("{}: \"preset\" must be a preset's name", origin);
    applyPreset(result, document["preset"].get<std::string>(), origin);
  }
  auto table = settingsTable(result);
  for (const auto& [group, members] : document.items()) {
    if (group == "preset") continue;
    if (!members.is_object()) fail("{}: '{}' must be an object of settings", origin, group);
    for (const auto& [name, value] : members.items())
      assign(*findEntry(table, group + "." + name, origin), value, origin);
  }
  settings = result;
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
