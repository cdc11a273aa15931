// The performance part of the viewer's panel: per-pass GPU times (latest, average, a history plot), frame time,
// GPU memory per resource and scene statistics.
#pragma once

#include <string>
#include <vector>

#include "gl/timer.h"
#include "render/renderer.h"

namespace lucent {

struct SceneStatistics {
  size_t triangles = 0, materials = 0, lights = 0, cameras = 0;
  long long voxelsOccupied = -1;  // -1: not counted yet
};

void drawPerformancePanel(const gl::GpuTimers& timers, const std::vector<MemoryEntry>& memory,
                          const SceneStatistics& statistics, double cpuFrameMs);

}  // namespace lucent
