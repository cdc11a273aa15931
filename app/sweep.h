// Benchmark sweep files (bench/*.json, `lucent bench`): their parsing and the settings of each point, apart from
// the command so that the fuzz target (tests/fuzz) reads them as the command does.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "render/settings.h"

namespace lucent::app {

using nlohmann::json;
namespace fs = std::filesystem;

// Another scene placed into a sweep's scene (scene/compose.h): translation, then a turn about +Y, then a uniform
// scale.
struct SweepAddition {
  std::string path;
  glm::vec3 translation{0.0f};
  float rotationY = 0.0f;  // degrees
  float scale = 1.0f;
};

struct SweepScene {
  std::string path;  // as written; "default" = the built-in Cornell box
  int camera = 0;
  std::vector<SweepAddition> add;
  int animation = -1;  // the scene's animation played during the warm-up and the measured frames (-1: none)
  std::string reference, referenceOneBounce;  // as written (may hold {width}/{height}); empty = none
  std::string environment;                    // an environment map (as --environment); empty = none
  bool sky = false;                           // the clear sky of the file's own sun (as --sky)
};

struct SweepPoint {
  std::vector<std::pair<std::string, json>> assignments;  // applied after the base, in order
};

struct Sweep {
  fs::path file;
  std::string name;
  int warmup = 3, frames = 16;
  int warmupMs = 500;  // the warm-up also lasts at least this long (GPU clocks ramp up after the CPU-only gaps)
  bool saveImages = false;
  // false: the frames are timed while the bounce feedback still converges (as after a light or an object moved)
  // instead of after `lucent render`'s settling.
  bool settle = true;
  std::vector<SweepScene> scenes;
  std::vector<std::pair<int, int>> resolutions;
  std::vector<std::pair<std::string, json>> base;
  std::vector<SweepPoint> points;
  std::vector<std::string> sweptKeys;  // keys that grid or points set, in order of first appearance
};

// Every problem is an Error naming `file`.
Sweep parseSweep(const fs::path& file);
Sweep parseSweepText(const std::string& text, const fs::path& file);
// The settings of point `pointIndex`: the base, the point's assignments in order, then `extra` (--set).
Settings pointSettings(const Sweep& sweep, size_t pointIndex, const std::vector<std::string>& extra);
std::string settingValueText(const json& value);

}  // namespace lucent::app
