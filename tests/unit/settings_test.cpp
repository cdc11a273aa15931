#include "render/settings.h"

#include <gtest/gtest.h>

#include "core/error.h"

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
  expectError([&] { applySetting(s, "voxel.groupAverageSlots=100"); }, "must be -1, 0 or a power of two in [64, 512]");
  expectError([&] { applySettingsJson(s, "{\"shadow\": {\"enabled\": 3}}", "x.json"); }, "x.json: shadow.enabled");
  expectError([&] { applySettingsJson(s, "{\"shadow\": ", "x.json"); }, "x.json: not valid JSON");
  expectError([&] { applySettingsJson(s, "{\"tonemap\": {\"exposure\": 1e9}}", "x.json"); }, "outside");
  expectError([&] { loadSettingsFile(s, "/nonexistent/settings.json"); }, "/nonexistent/settings.json: file not found");
}

}  // namespace
}  // namespace lucent
