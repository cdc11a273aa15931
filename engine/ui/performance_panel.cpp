#include "ui/performance_panel.h"

#include <imgui.h>

#include <algorithm>
#include <numeric>

namespace lucent {

void drawPerformancePanel(const gl::GpuTimers& timers, const std::vector<MemoryEntry>& memory,
                          const SceneStatistics& statistics, double cpuFrameMs) {
  ImGui::Text("frame %.2f ms (CPU, %.0f fps)", cpuFrameMs, cpuFrameMs > 0 ? 1000.0 / cpuFrameMs : 0.0);
  if (ImGui::BeginTable("passes", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("pass");
    ImGui::TableSetupColumn("last ms");
    ImGui::TableSetupColumn("avg ms");
    ImGui::TableHeadersRow();
    const auto& ran = timers.passesThisFrame();
    for (const std::string& pass : timers.passOrder()) {
      const auto& samples = timers.samples(pass);
      if (samples.empty()) continue;
      size_t n = std::min<size_t>(samples.size(), 120);
      double average =
          std::accumulate(samples.end() - static_cast<std::ptrdiff_t>(n), samples.end(), 0.0) / static_cast<double>(n);
      bool thisFrame = std::find(ran.begin(), ran.end(), pass) != ran.end();
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(thisFrame ? ImVec4(1, 1, 1, 1) : ImVec4(0.5f, 0.5f, 0.5f, 1), "%s", pass.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", samples.back());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", average);
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("grey: did not run this frame (nothing it depends on changed)");
  for (const std::string& pass : timers.passOrder()) {
    const auto& samples = timers.samples(pass);
    if (samples.size() < 2) continue;
    size_t n = std::min<size_t>(samples.size(), 240);
    std::vector<float> history(samples.end() - static_cast<std::ptrdiff_t>(n), samples.end());
    ImGui::PlotLines(pass.c_str(), history.data(), static_cast<int>(history.size()), 0, nullptr, 0.0f, FLT_MAX,
                     ImVec2(0, 30));
  }
  if (ImGui::TreeNodeEx("GPU memory", ImGuiTreeNodeFlags_DefaultOpen)) {
    size_t total = 0;
    for (const MemoryEntry& entry : memory) {
      ImGui::Text("%-34s %9.2f MiB", entry.resource.c_str(), static_cast<double>(entry.bytes) / (1 << 20));
      total += entry.bytes;
    }
    ImGui::Text("%-34s %9.2f MiB", "total", static_cast<double>(total) / (1 << 20));
    ImGui::TreePop();
  }
  ImGui::Text("%zu triangles, %zu materials, %zu lights, %zu cameras", statistics.triangles, statistics.materials,
              statistics.lights, statistics.cameras);
  if (statistics.voxelsOccupied >= 0) ImGui::Text("%lld voxels occupied", statistics.voxelsOccupied);
}

}  // namespace lucent
