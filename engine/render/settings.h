// Renderer settings: plain structs with defaults. Each field's key, range, unit and documentation live in one
// table (settingsTable), which the JSON reader/writer, `--set key=value` and the viewer's panel all use, so a key
// means the same everywhere.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>

namespace lucent {

struct ShadowSettings {
  bool enabled = true;
  bool updateEveryFrame = false;  // re-render shadow maps every frame (moving lights, timing); else only on change
  int resolution = 2048;       // shadow map texels per side, [256, 8192]
  int maxShadowedLights = 8;   // lights (in scene order) that get shadow maps; the rest are unshadowed, [0, 64]
  float pcfRadius = 1.5f;      // PCF kernel radius in texels, [0, 4]; 0 = a single hardware-filtered tap
  float normalOffset = 1.0f;   // receiver offset along its normal, in shadow-map texels, [0, 8]
  float slopeBias = 2.0f;      // glPolygonOffset factor while rendering the map, [0, 16]
  float constantBias = 2.0f;   // glPolygonOffset units while rendering the map, [0, 64]
};

enum class ToneMapOperator { none, khronosPbrNeutral, aces };

struct ToneMapSettings {
  ToneMapOperator op = ToneMapOperator::khronosPbrNeutral;
  float exposure = 0.0f;  // exposure compensation in EV (stops), [-20, 20]; the HDR image is scaled by 2^EV
};

enum class DebugView { final, albedo, normal, roughness, metallic, emissive, depth, shadow };

struct RenderSettings {
  glm::vec3 background{0.0f};  // radiance where no surface is seen (W/sr/m^2 per channel), [0, 1e6]
  DebugView debugView = DebugView::final;
  int frames = 1;              // frames `lucent render` draws; >1 gives median GPU timings, [1, 10000]
};

struct Settings {
  RenderSettings render;
  ShadowSettings shadow;
  ToneMapSettings tonemap;
};

// One row of the table: a pointer into a Settings instance plus its metadata.
struct SettingEntry {
  std::string key;   // "group.name"
  std::string doc;   // one line: meaning and unit
  double min = 0, max = 0;
  std::vector<std::string> choices;  // for enums: names, in enum order
  std::variant<bool*, int*, float*, glm::vec3*> value;
};

std::vector<SettingEntry> settingsTable(Settings& settings);

// Applies "key=value" (value in JSON syntax or a bare enum name). Throws Error naming `origin` and the key.
void applySetting(Settings& settings, const std::string& assignment, const std::string& origin = "--set");
void loadSettingsFile(Settings& settings, const std::string& path);
std::string settingsToJson(const Settings& settings);  // every key, grouped by struct, pretty-printed
void applySettingsJson(Settings& settings, const std::string& json, const std::string& origin);

}  // namespace lucent
