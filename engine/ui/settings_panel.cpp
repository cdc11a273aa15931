#include "ui/settings_panel.h"

#include <fmt/format.h>
#include <imgui.h>

namespace lucent {

bool drawSettingsPanel(Settings& settings) {
  Settings edited = settings;
  std::vector<SettingEntry> table = settingsTable(edited);
  std::string openGroup;
  bool groupOpen = false;
  for (SettingEntry& entry : table) {
    size_t dot = entry.key.find('.');
    std::string group = entry.key.substr(0, dot), name = entry.key.substr(dot + 1);
    if (group != openGroup) {
      openGroup = group;
      groupOpen = ImGui::CollapsingHeader(group.c_str(),
                                          group == "voxel" || group == "cone" ? ImGuiTreeNodeFlags_DefaultOpen : 0);
    }
    if (!groupOpen) continue;
    ImGui::PushID(entry.key.c_str());
    std::visit(
        [&](auto* field) {
          using T = std::remove_pointer_t<decltype(field)>;
          if constexpr (std::is_same_v<T, bool>) {
            ImGui::Checkbox(name.c_str(), field);
          } else if constexpr (std::is_same_v<T, int>) {
            if (!entry.choices.empty()) {
              int index = *field;
              const char* preview = entry.choices[static_cast<size_t>(index)].c_str();
              if (ImGui::BeginCombo(name.c_str(), preview)) {
                for (size_t i = 0; i < entry.choices.size(); ++i)
                  if (ImGui::Selectable(entry.choices[i].c_str(), static_cast<int>(i) == index))
                    *field = static_cast<int>(i);
                ImGui::EndCombo();
              }
            } else if (entry.key == "voxel.resolution") {
              // Powers of two only: a slider over the exponent.
              int exponent = 0;
              while ((1 << exponent) < *field) ++exponent;
              if (ImGui::SliderInt(name.c_str(), &exponent, 5, 9, fmt::format("{}", 1 << exponent).c_str()))
                *field = 1 << exponent;
            } else {
              ImGui::SliderInt(name.c_str(), field, static_cast<int>(entry.min), static_cast<int>(entry.max));
            }
          } else if constexpr (std::is_same_v<T, float>) {
            bool wide = entry.max - entry.min > 1000.0;
            if (wide)
              ImGui::DragFloat(name.c_str(), field, 0.01f, static_cast<float>(entry.min),
                               static_cast<float>(entry.max));
            else
              ImGui::SliderFloat(name.c_str(), field, static_cast<float>(entry.min), static_cast<float>(entry.max));
          } else {
            if (entry.max <= 1e6 && entry.min >= 0)
              ImGui::ColorEdit3(name.c_str(), &field->x, ImGuiColorEditFlags_HDR | ImGuiColorEditFlags_Float);
            else
              ImGui::DragFloat3(name.c_str(), &field->x, 0.01f);
          }
        },
        entry.value);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s\n%s  [%g, %g]", entry.key.c_str(), entry.doc.c_str(), entry.min, entry.max);
    ImGui::PopID();
  }
  bool changed = settingsToJson(edited) != settingsToJson(settings);
  if (changed) settings = edited;
  return changed;
}

}  // namespace lucent
