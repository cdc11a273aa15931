#include "cli.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

#include "scene/animation.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"

namespace lucent::app {

Args::Args(int argc, char** argv, int first) {
  for (int i = first; i < argc; ++i) args_.emplace_back(argv[i]);
  used_.assign(args_.size(), false);
}

bool Args::flag(const std::string& name) {
  bool found = false;
  for (size_t i = 0; i < args_.size(); ++i)
    if (!used_[i] && args_[i] == name) used_[i] = found = true;
  return found;
}

std::vector<std::string> Args::values(const std::string& name) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i] || args_[i] != name) continue;
    if (i + 1 >= args_.size()) throw UsageError{name + " needs a value"};
    used_[i] = used_[i + 1] = true;
    out.push_back(args_[i + 1]);
    ++i;
  }
  return out;
}

std::optional<std::string> Args::value(const std::string& name) {
  auto all = values(name);
  if (all.empty()) return std::nullopt;
  return all.back();
}

std::optional<int> Args::intValue(const std::string& name, int min, int max) {
  auto text = value(name);
  if (!text) return std::nullopt;
  int result = 0;
  auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), result);
  if (error != std::errc() || end != text->data() + text->size() || result < min || result > max)
    throw UsageError{fmt::format("{} must be an integer in [{}, {}], not '{}'", name, min, max, *text)};
  return result;
}

std::optional<float> Args::floatValue(const std::string& name) {
  auto text = value(name);
  if (!text) return std::nullopt;
  float result = 0.0f;
  auto [end, error] = std::from_chars(text->data(), text->data() + text->size(), result);
  if (error != std::errc() || end != text->data() + text->size() || !std::isfinite(result))
    throw UsageError{fmt::format("{} must be a finite number, not '{}'", name, *text)};
  return result;
}

std::vector<std::string> Args::positional() {
  std::vector<std::string> out;
  for (size_t i = 0; i < args_.size(); ++i) {
    if (used_[i]) continue;
    if (args_[i].size() > 1 && args_[i][0] == '-') throw UsageError{"unknown option " + args_[i]};
    out.push_back(args_[i]);
  }
  return out;
}

Settings settingsFromArgs(Args& args) {
  Settings settings;
  if (auto preset = args.value("--preset")) applyPreset(settings, *preset);
  if (auto file = args.value("--settings")) loadSettingsFile(settings, *file);
  for (const std::string& assignment : args.values("--set")) applySetting(settings, assignment);
  return settings;
}

PoseArgs poseFromArgs(Args& args) {
  PoseArgs pose;
  std::optional<int> animation = args.intValue("--animation", 0, 1 << 20);
  pose.animation = animation.value_or(0);
  pose.time = args.floatValue("--time");
  if (animation && !pose.time) throw UsageError{"--animation needs --time"};
  return pose;
}

void applyPose(const PoseArgs& pose, Scene& scene) {
  if (!pose.time) return;
  if (scene.animations.empty()) throw UsageError{fmt::format("--time: {} has no animation of its nodes", scene.source)};
  if (static_cast<size_t>(pose.animation) >= scene.animations.size())
    throw UsageError{
        fmt::format("--animation {}: {} has {} animation(s)", pose.animation, scene.source, scene.animations.size())};
  poseScene(scene, pose.animation, *pose.time);
}

Scene sceneFromArgs(const std::vector<std::string>& positional, const std::optional<std::string>& environment,
                    bool sky) {
  if (positional.size() > 1) throw UsageError{"expected at most one scene file"};
  if (sky && environment) throw UsageError{"--sky and --environment each give the scene an environment: give one"};
  Environment map = environment ? loadEnvironment(*environment) : Environment{};
  GltfOptions options;
  options.defaultSun = !map.present();
  Scene scene = positional.empty() ? loadDefaultScene(options) : loadGltf(positional[0], options);
  if (map.present()) setEnvironment(scene, std::move(map));
  if (sky) setSkyOfSun(scene);
  return scene;
}

}  // namespace lucent::app
