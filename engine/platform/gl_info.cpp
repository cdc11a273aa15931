#include "platform/gl_info.h"

#include <epoxy/gl.h>

#include <cstdio>

namespace lucent {

#ifndef GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX
#define GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX 0x9047
#define GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX 0x9049
#endif

bool hasExtension(const char* name) { return epoxy_has_gl_extension(name); }

bool anisotropicFilteringBounded(const std::string& renderer, const std::string& version) {
  if (renderer.find("llvmpipe") == std::string::npos) return true;
  size_t mesa = version.find("Mesa ");
  if (mesa == std::string::npos) return false;  // an llvmpipe that does not say its version: assume the old filter
  int major = 0, minor = 0;
  if (std::sscanf(version.c_str() + mesa + 5, "%d.%d", &major, &minor) != 2) return false;
  return major > 25 || (major == 25 && minor >= 1);
}

bool anisotropicFilteringBounded() {
  auto string = [](GLenum name) {
    const GLubyte* value = glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string();
  };
  return anisotropicFilteringBounded(string(GL_RENDERER), string(GL_VERSION));
}

GlInfo queryGlInfo() {
  auto string = [](GLenum name) {
    const GLubyte* value = glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string("?");
  };
  GlInfo info;
  info.vendor = string(GL_VENDOR);
  info.renderer = string(GL_RENDERER);
  info.version = string(GL_VERSION);
  info.glsl = string(GL_SHADING_LANGUAGE_VERSION);
  info.features = {
      {"GL_NV_conservative_raster",
       "hardware conservative rasterization for voxelization (else geometry-shader expansion)", true},
      {"GL_EXT_texture_filter_anisotropic", "anisotropic filtering of material textures", true},
      {"GL_NVX_gpu_memory_info", "driver-reported GPU memory", true},
      {"GL_ARB_sparse_texture", "sparse voxel volumes (commit only occupied bricks)"},
      {"GL_ARB_sparse_texture2", "sparse texture residency queries in shaders"},
      {"GL_ARB_bindless_texture", "material textures without per-draw binding"},
      {"GL_NV_shader_atomic_fp16_vector", "fp16 vector atomics for radiance accumulation"},
      {"GL_NV_shader_atomic_float", "float atomics"},
      {"GL_ARB_fragment_shader_interlock", "ordered voxel writes instead of compare-and-swap loops"},
      {"GL_KHR_shader_subgroup", "subgroup reductions in tiled light culling"},
  };
  for (OptionalFeature& feature : info.features) feature.present = hasExtension(feature.extension.c_str());
  for (OptionalFeature& feature : info.features)
    if (feature.extension == "GL_EXT_texture_filter_anisotropic" && feature.present &&
        !anisotropicFilteringBounded(info.renderer, info.version)) {
      feature.usedNow = false;
      feature.use += " (not used: this llvmpipe's filter ignores the gradients and the maximum anisotropy)";
    }
  if (hasExtension("GL_NVX_gpu_memory_info")) {
    GLint kib = 0;
    glGetIntegerv(GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, &kib);
    info.dedicatedMemoryMiB = kib / 1024;
    glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &kib);
    info.availableMemoryMiB = kib / 1024;
  }
  return info;
}

long long driverMemoryAvailableMiB() {
  if (!hasExtension("GL_NVX_gpu_memory_info")) return -1;
  GLint available = 0;
  glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &available);
  return available / 1024;
}

long long driverMemoryUsedMiB() {
  if (!hasExtension("GL_NVX_gpu_memory_info")) return -1;
  GLint total = 0, available = 0;
  glGetIntegerv(GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, &total);
  glGetIntegerv(GL_GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX, &available);
  return (total - available) / 1024;
}

}  // namespace lucent
