#include "ui/settings_panel.h"

#include <fmt/format.h>
#include <imgui.h>

#include <algorithm>

#include "core/error.h"

namespace lucent {

std::string applyPanelEdit(Settings& settings, const std::string& key, const std::string& valueJson) {
  try {
    applySetting(settings, key + "=" + valueJson, "viewer");
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}

namespace {

// The entry's current value as the JSON text `--set` takes.
std::string valueText(const SettingEntry& entry) {
  return std::visit(
      [&](auto* field) -> std::string {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>)
          return *field ? "true" : "false";
        else if constexpr (std::is_same_v<T, int>)
          return entry.choices.empty() ? std::to_string(*field)
                                       : "\"" + entry.choices[static_cast<size_t>(*field)] + "\"";
        else if constexpr (std::is_same_v<T, float>)
          return fmt::format("{}", *field);
        else
          return fmt::format("[{}, {}, {}]", field->x, field->y, field->z);
      },
      entry.value);
}

std::string valuesText(const SettingEntry& entry) {
  if (!entry.choices.empty()) {
    std::string names;
    for (const std::string& name : entry.choices) names += (names.empty() ? "" : ", ") + name;
    return names;
  }
  if (!entry.allowed.empty()) {
    std::string values;
    for (int value : entry.allowed) values += (values.empty() ? "" : ", ") + std::to_string(value);
    return values;
  }
  return fmt::format("[{}, {}]", entry.min, entry.max);
}

// One widget editing *field in place.
void drawWidget(const SettingEntry& entry, const std::string& name) {
  std::visit(
      [&](auto* field) {
        using T = std::remove_pointer_t<decltype(field)>;
        if constexpr (std::is_same_v<T, bool>) {
          ImGui::Checkbox(name.c_str(), field);
        } else if constexpr (std::is_same_v<T, int>) {
          if (!entry.choices.empty() || !entry.allowed.empty()) {
            bool named = !entry.choices.empty();
            size_t count = named ? entry.choices.size() : entry.allowed.size();
            auto label = [&](size_t i) { return named ? entry.choices[i] : std::to_string(entry.allowed[i]); };
            auto current = [&](size_t i) { return named ? static_cast<int>(i) == *field : entry.allowed[i] == *field; };
            std::string preview;
            for (size_t i = 0; i < count; ++i)
              if (current(i)) preview = label(i);
            if (ImGui::BeginCombo(name.c_str(), preview.c_str())) {
              for (size_t i = 0; i < count; ++i)
                if (ImGui::Selectable(label(i).c_str(), current(i)))
                  *field = named ? static_cast<int>(i) : entry.allowed[i];
              ImGui::EndCombo();
            }
          } else {
            ImGui::SliderInt(name.c_str(), field, static_cast<int>(entry.min), static_cast<int>(entry.max));
          }
        } else if constexpr (std::is_same_v<T, float>) {
          auto min = static_cast<float>(entry.min), max = static_cast<float>(entry.max);
          if (entry.max - entry.min > 1000.0)
            ImGui::DragFloat(name.c_str(), field, 0.01f, min, max);
          else
            ImGui::SliderFloat(name.c_str(), field, min, max);
        } else {
          if (entry.min >= 0)
            ImGui::ColorEdit3(name.c_str(), &field->x, ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float);
          else
            ImGui::DragFloat3(name.c_str(), &field->x, 0.01f);
        }
      },
      entry.value);
}

}  // namespace

bool drawSettingsPanel(Settings& settings, std::string& error) {
  // Widgets edit a copy; each value that changed is then applied to `settings` through applyPanelEdit, so a value
  // typed past a slider's range (ctrl+click) is refused like a bad --set.
  Settings edited = settings;
  std::vector<SettingEntry> table = settingsTable(edited);
  Settings original = settings;
  std::vector<SettingEntry> before = settingsTable(original);
  std::string openGroup;
  bool groupOpen = false, changed = false;
  // Presets first: each applies its keys through the same table (applyPreset), as --preset does.
  ImGui::TextUnformatted("preset");
  for (const Preset& preset : presets()) {
    ImGui::SameLine();
    if (ImGui::Button(preset.name.c_str())) {
      try {
        applyPreset(settings, preset.name, "viewer");
        return true;
      } catch (const Error& e) {
        error = e.what();
      }
    }
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", preset.doc.c_str());
  }
  for (size_t i = 0; i < table.size(); ++i) {
    const SettingEntry& entry = table[i];
    size_t dot = entry.key.find('.');
    std::string group = entry.key.substr(0, dot), name = entry.key.substr(dot + 1);
    if (group != openGroup) {
      openGroup = group;
      groupOpen = ImGui::CollapsingHeader(group.c_str(),
                                          group == "voxel" || group == "cone" ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    }
    if (!groupOpen) continue;
    ImGui::PushID(entry.key.c_str());
    drawWidget(entry, name);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s\nvalues: %s", entry.key.c_str(), entry.doc.c_str(), valuesText(entry).c_str());
    ImGui::PopID();
    std::string now = valueText(entry);
    if (now == valueText(before[i])) continue;
    std::string problem = applyPanelEdit(settings, entry.key, now);
    if (problem.empty())
      changed = true;
    else
      error = problem;
  }
  return changed;
}

}  // namespace lucent
