#include "render/settings.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/error.h"
#include "ui/settings_panel.h"

namespace lucent {
namespace {

TEST(Settings, DefaultsLieInsideTheirDocumentedRanges) {
  Settings settings;
  for (const SettingEntry& entry : settingsTable(settings)) {
    EXPECT_FALSE(entry.doc.empty()) << entry.key;
    EXPECT_LE(entry.min, entry.max) << entry.key;
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, int> || std::is_same_v<T, float>) {
            EXPECT_GE(*field, entry.min) << entry.key;
            EXPECT_LE(*field, entry.max) << entry.key;
          }
        },
        entry.value);
  }
}

TEST(Settings, KeysAreUniqueAndGrouped) {
  Settings settings;
  auto table = settingsTable(settings);
  for (size_t i = 0; i < table.size(); ++i) {
    EXPECT_NE(table[i].key.find('.'), std::string::npos) << table[i].key;
    for (size_t j = i + 1; j < table.size(); ++j) EXPECT_NE(table[i].key, table[j].key);
  }
}

TEST(Settings, SetAssignsEachType) {
  Settings settings;
  applySetting(settings, "shadow.resolution=1024");
  applySetting(settings, "shadow.enabled=false");
  applySetting(settings, "tonemap.exposure=-1.5");
  applySetting(settings, "tonemap.operator=aces");
  applySetting(settings, "render.background=[0.5, 1, 2]");
  EXPECT_EQ(settings.shadow.resolution, 1024);
  EXPECT_FALSE(settings.shadow.enabled);
  EXPECT_FLOAT_EQ(settings.tonemap.exposure, -1.5f);
  EXPECT_EQ(settings.tonemap.op, ToneMapOperator::aces);
  EXPECT_EQ(settings.render.background, glm::vec3(0.5f, 1.0f, 2.0f));
}

TEST(Settings, JsonRoundTripKeepsEveryValue) {
  Settings a;
  applySetting(a, "shadow.pcfRadius=2.25");
  applySetting(a, "render.debugView=normal");
  applySetting(a, "tonemap.operator=none");
  Settings b;
  applySettingsJson(b, settingsToJson(a), "round trip");
  EXPECT_EQ(settingsToJson(a), settingsToJson(b));
  EXPECT_FLOAT_EQ(b.shadow.pcfRadius, 2.25f);
  EXPECT_EQ(b.render.debugView, DebugView::normal);
}

void expectError(const std::function<void()>& action, const std::string& fragment) {
  try {
    action();
    ADD_FAILURE() << "no error; expected one containing '" << fragment << "'";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos) << error.what();
  }
}

TEST(Settings, BadValuesNameTheKeyAndTheProblem) {
  Settings s;
  expectError([&] { applySetting(s, "shadow.resolution=99999"); }, "shadow.resolution = 99999 is outside [256, 8192]");
  expectError([&] { applySetting(s, "shadow.resolution=1.5"); }, "must be an integer");
  expectError([&] { applySetting(s, "shadow.nope=1"); }, "unknown setting 'shadow.nope'");
  expectError([&] { applySetting(s, "tonemap.operator=filmic"); }, "is not one of: none, khronos-pbr-neutral, aces");
  expectError([&] { applySetting(s, "novalue"); }, "is not key=value");
  expectError([&] { applySetting(s, "voxel.groupAverageSlots=100"); },
              "voxel.groupAverageSlots = 100 is not one of: -1, 0, 64, 128, 256, 512");
  expectError([&] { applySetting(s, "lights.tileSize=13"); }, "lights.tileSize = 13 is not one of: 8, 16, 32");
  expectError([&] { applySettingsJson(s, "{\"shadow\": {\"enabled\": 3}}", "x.json"); }, "x.json: shadow.enabled");
  expectError([&] { applySettingsJson(s, "{\"shadow\": ", "x.json"); }, "x.json: not valid JSON");
  expectError([&] { applySettingsJson(s, "{\"tonemap\": {\"exposure\": 1e9}}", "x.json"); }, "outside");
  expectError([&] { loadSettingsFile(s, "/nonexistent/settings.json"); }, "/nonexistent/settings.json: file not found");
}

// The three ways a value reaches the settings: `--set key=value`, a settings file, and the viewer's panel. Each
// returns the error line, or an empty string when the value was taken.
struct EntryPoint {
  const char* name;
  std::function<std::string(Settings&, const std::string& key, const std::string& value)> apply;
};

std::vector<EntryPoint> entryPoints() {
  auto guarded = [](const std::function<void()>& action) -> std::string {
    try {
      action();
      return {};
    } catch (const Error& e) {
      return e.what();
    }
  };
  return {{"--set",
           [=](Settings& s, const std::string& key, const std::string& value) {
             return guarded([&] { applySetting(s, key + "=" + value, "--set"); });
           }},
          {"settings file",
           [=](Settings& s, const std::string& key, const std::string& value) {
             size_t dot = key.find('.');
             std::string json = "{\"" + key.substr(0, dot) + "\": {\"" + key.substr(dot + 1) + "\": " + value + "}}";
             return guarded([&] { applySettingsJson(s, json, "x.json"); });
           }},
          {"viewer", [](Settings& s, const std::string& key, const std::string& value) {
             return applyPanelEdit(s, key, value);
           }}};
}

// Values each key must take (its bounds, or the ends of its set) and values it must refuse (one past each bound, a
// value between two allowed ones, a name it does not have), as JSON text.
void valuesFor(const SettingEntry& entry, std::vector<std::string>& good, std::vector<std::string>& bad) {
  auto number = [](double value) { return fmt::format("{}", value); };
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>) {
          good = {"false", "true"};
          bad = {"2", "\"yes\""};
        } else if constexpr (std::is_same_v<T, int>) {
          if (!entry.choices.empty()) {
            good = {"\"" + entry.choices.front() + "\"", "\"" + entry.choices.back() + "\""};
            bad = {"\"no-such-name\"", number(static_cast<double>(entry.choices.size()) + 100)};
          } else if (!entry.allowed.empty()) {
            good = {number(entry.allowed.front()), number(entry.allowed.back())};
            bad = {number(entry.min - 1), number(entry.max + 1)};
            for (size_t i = 0; i + 1 < entry.allowed.size(); ++i)
              if (entry.allowed[i + 1] - entry.allowed[i] > 1) bad.push_back(number(entry.allowed[i] + 1));
          } else {
            good = {number(entry.min), number(entry.max)};
            bad = {number(entry.min - 1), number(entry.max + 1), number(entry.min + 0.5)};
          }
        } else {
          double past = std::max(1e-3 * (entry.max - entry.min), 1e-6 * std::max(std::abs(entry.max), 1.0));
          std::vector<double> in = {entry.min, entry.max}, out = {entry.min - past, entry.max + past};
          for (double v : in) good.push_back(std::is_same_v<T, float> ? number(v) : fmt::format("[{0}, {0}, {0}]", v));
          for (double v : out)
            bad.push_back(std::is_same_v<T, float> ? number(v) : fmt::format("[{0}, {1}, {1}]", v, entry.min));
          bad.push_back("\"text\"");
        }
      },
      entry.value);
}

TEST(Settings, EveryKeyTakesItsBoundsAndRefusesValuesPastThemThroughEveryEntryPoint) {
  Settings defaults;
  std::vector<SettingEntry> table = settingsTable(defaults);
  ASSERT_GT(table.size(), 60u);
  for (const SettingEntry& entry : table) {
    std::vector<std::string> good, bad;
    valuesFor(entry, good, bad);
    for (const EntryPoint& way : entryPoints()) {
      for (const std::string& value : good) {
        Settings s;
        std::string error = way.apply(s, entry.key, value);
        EXPECT_EQ(error, "") << way.name << ": " << entry.key << " = " << value;
        EXPECT_NO_THROW(validateSettings(s, "test")) << way.name << ": " << entry.key << " = " << value;
      }
      for (const std::string& value : bad) {
        Settings s;
        std::string error = way.apply(s, entry.key, value);
        EXPECT_NE(error.find(entry.key), std::string::npos)
            << way.name << ": " << entry.key << " = " << value << " was taken (error: '" << error << "')";
        EXPECT_TRUE(s == Settings{}) << way.name << ": " << entry.key << " = " << value << " changed the settings";
      }
    }
  }
}

TEST(Settings, ValidationRefusesWhatTheTableRefuses) {
  // What reaches the renderer without the table (a struct filled in code) is checked against the same entries.
  Settings s;
  s.lights.tileSize = 13;
  expectError([&] { validateSettings(s, "renderer"); }, "renderer: lights.tileSize = 13 is not one of: 8, 16, 32");
  s = Settings{};
  s.cone.downsample = 3;
  expectError([&] { validateSettings(s, "renderer"); }, "cone.downsample = 3 is not one of: 1, 2, 4");
  s = Settings{};
  s.render.msaa = 3;
  expectError([&] { validateSettings(s, "renderer"); }, "render.msaa = 3");
  s = Settings{};
  s.cone.stepFactor = 0.0f;
  expectError([&] { validateSettings(s, "renderer"); }, "cone.stepFactor = 0 is outside [0.1, 2]");
  EXPECT_NO_THROW(validateSettings(Settings{}, "renderer"));
}

TEST(Settings, PresetsReplaceEachOtherAndBalancedIsTheDefaults) {
  ASSERT_EQ(presets().size(), 3u);
  Settings s;
  for (const Preset& preset : presets()) EXPECT_NO_THROW(applyPreset(s, preset.name)) << preset.name;
  s = Settings{};
  applyPreset(s, "accurate");
  EXPECT_EQ(s.voxel.resolution, 256);
  EXPECT_EQ(s.cone.downsample, 1);
  EXPECT_EQ(s.voxel.feedbackStagger, 1);
  applyPreset(s, "fast");
  EXPECT_EQ(s.voxel.resolution, 64);
  EXPECT_FLOAT_EQ(s.voxel.feedbackTolerance, Settings{}.voxel.feedbackTolerance);  // accurate's value went back
  applyPreset(s, "balanced");
  EXPECT_TRUE(s == Settings{});
  // A preset leaves what it does not set alone; a settings file may name one, applied before its groups.
  s = Settings{};
  s.tonemap.exposure = 1.0f;
  applyPreset(s, "fast");
  EXPECT_FLOAT_EQ(s.tonemap.exposure, 1.0f);
  Settings file;
  applySettingsJson(file, R"({"preset": "accurate", "voxel": {"resolution": 128}})", "x.json");
  EXPECT_EQ(file.voxel.resolution, 128);
  EXPECT_EQ(file.cone.diffuseCones, ConeSet::sixteen);
  expectError([&] { applyPreset(s, "ultra"); }, "--preset: preset 'ultra' is not one of: fast, balanced, accurate");
  expectError([&] { applySettingsJson(s, R"({"preset": 3})", "x.json"); }, "x.json: \"preset\" must be");
}

TEST(Settings, SettingKeyNamesAFieldByItsAddress) {
  Settings s;
  EXPECT_EQ(settingKey(s, &s.render.msaa), "render.msaa");
  EXPECT_EQ(settingKey(s, &s.voxel.conservative), "voxel.conservative");
  EXPECT_EQ(settingKey(s, &s.tonemap.exposure), "tonemap.exposure");
}

TEST(Settings, CompareEqualOnlyWhenEveryFieldIs) {
  Settings a, b;
  EXPECT_TRUE(a == b);
  for (SettingEntry& entry : settingsTable(b)) {
    Settings changed;
    auto table = settingsTable(changed);
    for (SettingEntry& e : table)
      if (e.key == entry.key)
        std::visit(
            [&](auto* field) {
              using T = std::remove_pointer_t<decltype(field)>;
              if constexpr (std::is_same_v<T, bool>)
                *field = !*field;
              else if constexpr (std::is_same_v<T, glm::vec3>)
                field->x += 1.0f;
              else
                *field = *field + 1;
            },
            e.value);
    EXPECT_FALSE(changed == a) << entry.key;
  }
}

}  // namespace
}  // namespace lucent
