#include "sweep.h"

#include <cmath>
#include <set>

#include "core/error.h"
#include "core/file.h"

namespace lucent::app {

std::string settingValueText(const json& value) { return value.is_string() ? value.get<std::string>() : value.dump(); }

namespace {

std::vector<std::pair<std::string, json>> settingMap(const json& object, const std::string& file,
                                                     const std::string& what) {
  if (!object.is_object()) fail("{}: {} must be an object of \"key\": value settings", file, what);
  std::vector<std::pair<std::string, json>> out;
  for (const auto& [key, value] : object.items()) out.emplace_back(key, value);
  return out;
}

int intMember(const json& object, const char* key, int fallback, int min, int max, const std::string& file) {
  if (!object.contains(key)) return fallback;
  const json& value = object[key];
  if (!value.is_number_integer() || value.get<long long>() < min || value.get<long long>() > max)
    fail("{}: \"{}\" must be an integer in [{}, {}]", file, key, min, max);
  return value.get<int>();
}

std::string stringMember(const json& object, const char* key, const std::string& file, const std::string& where) {
  if (!object.contains(key)) return {};
  if (!object[key].is_string()) fail("{}: {} \"{}\" must be a string", file, where, key);
  return object[key].get<std::string>();
}

}  // namespace

Sweep parseSweep(const fs::path& file) { return parseSweepText(readFile(file), file); }

Sweep parseSweepText(const std::string& text, const fs::path& file) {
  Sweep sweep;
  sweep.file = file;
  std::string origin = file.string();
  json document = json::parse(text, nullptr, false);
  if (document.is_discarded()) fail("{}: not valid JSON", origin);
  if (!document.is_object()) fail("{}: the top level must be an object", origin);
  static const std::set<std::string> known = {"name",   "warmup",      "warmup_ms", "frames", "save_images", "settle",
                                              "scenes", "resolutions", "base",      "grid",   "points"};
  for (const auto& [key, value] : document.items())
    if (!known.count(key)) fail("{}: unknown member \"{}\"", origin, key);
  sweep.name = stringMember(document, "name", origin, "the top-level");
  if (sweep.name.empty()) sweep.name = file.stem().string();
  sweep.warmup = intMember(document, "warmup", 3, 0, 10000, origin);
  sweep.frames = intMember(document, "frames", 16, 1, 10000, origin);
  sweep.warmupMs = intMember(document, "warmup_ms", 500, 0, 600000, origin);
  if (document.contains("save_images")) {
    if (!document["save_images"].is_boolean()) fail("{}: \"save_images\" must be true or false", origin);
    sweep.saveImages = document["save_images"].get<bool>();
  }
  if (document.contains("settle")) {
    if (!document["settle"].is_boolean()) fail("{}: \"settle\" must be true or false", origin);
    sweep.settle = document["settle"].get<bool>();
  }

  if (!document.contains("scenes") || !document["scenes"].is_array() || document["scenes"].empty())
    fail("{}: \"scenes\" must be a non-empty array of {{\"path\": ...}} objects", origin);
  for (const json& entry : document["scenes"]) {
    if (!entry.is_object() || !entry.contains("path") || !entry["path"].is_string())
      fail("{}: every scene must be an object with a \"path\" string", origin);
    for (const auto& [key, value] : entry.items())
      if (key != "path" && key != "camera" && key != "reference" && key != "reference_one_bounce" &&
          key != "environment" && key != "add" && key != "animation" && key != "sky")
        fail("{}: unknown scene member \"{}\"", origin, key);
    SweepScene scene;
    scene.path = entry["path"].get<std::string>();
    scene.camera = intMember(entry, "camera", 0, 0, 1 << 20, origin);
    scene.reference = stringMember(entry, "reference", origin, "scene");
    scene.referenceOneBounce = stringMember(entry, "reference_one_bounce", origin, "scene");
    scene.environment = stringMember(entry, "environment", origin, "scene");
    scene.animation = intMember(entry, "animation", -1, 0, 1 << 20, origin);
    if (entry.contains("sky")) {
      if (!entry["sky"].is_boolean()) fail("{}: a scene's \"sky\" must be true or false", origin);
      scene.sky = entry["sky"].get<bool>();
    }
    if (entry.contains("add")) {
      if (!entry["add"].is_array()) fail("{}: a scene's \"add\" must be an array of {{\"path\": ...}} objects", origin);
      for (const json& added : entry["add"]) {
        if (!added.is_object() || !added.contains("path") || !added["path"].is_string())
          fail("{}: every entry of \"add\" must be an object with a \"path\" string", origin);
        SweepAddition a;
        for (const auto& [key, value] : added.items()) {
          if (key == "path") {
            a.path = value.get<std::string>();
          } else if (key == "translation") {
            if (!value.is_array() || value.size() != 3 || !value[0].is_number() || !value[1].is_number() ||
                !value[2].is_number())
              fail("{}: \"translation\" of an added scene must be [x, y, z], not {}", origin, value.dump());
            a.translation = glm::vec3(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
          } else if (key == "rotation_y" || key == "scale") {
            if (!value.is_number() || !std::isfinite(value.get<double>()) ||
                (key == "scale" && !(value.get<double>() > 0)))
              fail("{}: \"{}\" of an added scene must be a finite number{}, not {}", origin, key,
                   key == "scale" ? " above 0" : "", value.dump());
            (key == "scale" ? a.scale : a.rotationY) = value.get<float>();
          } else {
            fail("{}: unknown member \"{}\" of an added scene", origin, key);
          }
        }
        scene.add.push_back(a);
      }
    }
    sweep.scenes.push_back(scene);
  }

  if (document.contains("resolutions")) {
    const json& list = document["resolutions"];
    if (!list.is_array() || list.empty()) fail("{}: \"resolutions\" must be a non-empty array of [W, H]", origin);
    for (const json& pair : list) {
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_integer() || !pair[1].is_number_integer() ||
          pair[0].get<int>() < 1 || pair[1].get<int>() < 1 || pair[0].get<int>() > 16384 || pair[1].get<int>() > 16384)
        fail("{}: every resolution must be [width, height], integers in [1, 16384], not {}", origin, pair.dump());
      sweep.resolutions.emplace_back(pair[0].get<int>(), pair[1].get<int>());
    }
  } else {
    sweep.resolutions.emplace_back(1280, 720);
  }

  if (document.contains("base")) sweep.base = settingMap(document["base"], origin, "\"base\"");

  auto noteKey = [&](const std::string& key) {
    if (std::find(sweep.sweptKeys.begin(), sweep.sweptKeys.end(), key) == sweep.sweptKeys.end())
      sweep.sweptKeys.push_back(key);
  };
  // The grid's cartesian product, the first key varying slowest (nlohmann::json orders keys alphabetically).
  std::vector<SweepPoint> combinations(1);
  if (document.contains("grid")) {
    const json& grid = document["grid"];
    if (!grid.is_object()) fail("{}: \"grid\" must be an object of \"key\": [values]", origin);
    for (const auto& [key, values] : grid.items()) {
      if (!values.is_array() || values.empty())
        fail("{}: grid \"{}\" must be a non-empty array of values", origin, key);
      noteKey(key);
      std::vector<SweepPoint> next;
      for (const SweepPoint& combination : combinations)
        for (const json& value : values) {
          SweepPoint point = combination;
          point.assignments.emplace_back(key, value);
          next.push_back(point);
        }
      combinations = std::move(next);
    }
  }
  std::vector<SweepPoint> explicitPoints(1);
  if (document.contains("points")) {
    const json& list = document["points"];
    if (!list.is_array() || list.empty()) fail("{}: \"points\" must be a non-empty array of setting maps", origin);
    explicitPoints.clear();
    for (const json& entry : list) {
      SweepPoint point;
      point.assignments = settingMap(entry, origin, "every entry of \"points\"");
      for (const auto& [key, value] : point.assignments) noteKey(key);
      explicitPoints.push_back(point);
    }
  }
  for (const SweepPoint& combination : combinations)
    for (const SweepPoint& extra : explicitPoints) {
      SweepPoint point = combination;
      point.assignments.insert(point.assignments.end(), extra.assignments.begin(), extra.assignments.end());
      sweep.points.push_back(point);
    }
  return sweep;
}

Settings pointSettings(const Sweep& sweep, size_t pointIndex, const std::vector<std::string>& extra) {
  Settings settings;
  std::string origin = sweep.file.string() + " base";
  for (const auto& [key, value] : sweep.base) applySetting(settings, key + "=" + settingValueText(value), origin);
  origin = sweep.file.string() + " point " + std::to_string(pointIndex);
  for (const auto& [key, value] : sweep.points[pointIndex].assignments) {
    if (key == "preset" && value.is_string())
      applyPreset(settings, value.get<std::string>(), origin);
    else
      applySetting(settings, key + "=" + settingValueText(value), origin);
  }
  for (const std::string& assignment : extra) applySetting(settings, assignment, "--set");
  return settings;
}

}  // namespace lucent::app
