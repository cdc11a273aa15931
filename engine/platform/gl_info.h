// What the current GL context is and which optional features Lucent will use on it.
#pragma once

#include <string>
#include <vector>

namespace lucent {

struct OptionalFeature {
  std::string extension;
  std::string use;       // what Lucent does or will do with it
  bool usedNow = false;  // false: on Lucent's roadmap, not used by this build
  bool present = false;
};

struct GlInfo {
  std::string vendor, renderer, version, glsl;
  std::vector<OptionalFeature> features;
  long long dedicatedMemoryMiB = -1;  // GL_NVX_gpu_memory_info, -1 when unknown
  long long availableMemoryMiB = -1;
};

GlInfo queryGlInfo();
bool hasExtension(const char* name);
// Driver-reported GPU memory in use (MiB) where the driver tells (NVIDIA), else -1.
long long driverMemoryUsedMiB();
long long driverMemoryAvailableMiB();  // free GPU memory (MiB) where the driver tells, else -1

}  // namespace lucent
