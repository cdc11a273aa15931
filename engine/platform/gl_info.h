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
// Whether the driver's anisotropic filter bounds its work by the gradients a shader gives and by the sampler's
// maximum anisotropy. Mesa's llvmpipe before 25.1 does neither: it takes the footprint from the coordinates of
// neighbouring SIMD lanes and visits every texel of its box, so in a compute shader, where neighbouring lanes hold
// unrelated pixels or triangles, one fetch can visit millions of texels. Where it does not, material textures are
// filtered isotropically (trilinear).
bool anisotropicFilteringBounded();
// The same decision from the GL_RENDERER and GL_VERSION strings.
bool anisotropicFilteringBounded(const std::string& renderer, const std::string& version);
// Driver-reported GPU memory in use (MiB) where the driver tells (NVIDIA), else -1.
long long driverMemoryUsedMiB();
long long driverMemoryAvailableMiB();  // free GPU memory (MiB) where the driver tells, else -1

}  // namespace lucent
