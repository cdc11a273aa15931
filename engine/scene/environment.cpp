#include "scene/environment.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/log.h"
#include "glsl/shared/environment.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"

namespace lucent {

Environment loadEnvironment(const std::filesystem::path& path) {
  ImageRGBA32F image = readFloatImage(path);
  const std::string name = path.string();
  if (image.width < 1 || image.height < 1 || image.width > 16384 || image.height > 8192)
    fail("{}: an environment map is at most 16384 x 8192 texels, not {} x {}", name, image.width, image.height);
  Environment environment;
  environment.name = name;
  environment.width = image.width;
  environment.height = image.height;
  size_t texels = static_cast<size_t>(image.width) * static_cast<size_t>(image.height);
  environment.rgb.resize(texels * 3);
  for (size_t i = 0; i < texels; ++i)
    for (size_t c = 0; c < 3; ++c) {
      float value = image.pixels[i * 4 + c];
      if (!std::isfinite(value) || value < 0.0f)
        fail("{}: texel ({}, {}) holds {} in channel {}: an environment map holds radiance, finite and >= 0", name,
             i % static_cast<size_t>(image.width), i / static_cast<size_t>(image.width), value, "RGB"[c]);
      environment.rgb[i * 3 + c] = value;
    }
  if (image.width != 2 * image.height)
    log(LogLevel::warning, "{}: {} x {} is not twice as wide as high: read as latitude-longitude, it is stretched",
        name, image.width, image.height);
  return environment;
}

void setEnvironment(Scene& scene, Environment environment) {
  // The loader's default sun is the scene's last light, on its last node, added because the file brings no light.
  if (!scene.lights.empty() && scene.lights.back().name == kDefaultSunName && !scene.nodes.empty() &&
      scene.nodes.back().light == static_cast<int>(scene.lights.size()) - 1) {
    int node = static_cast<int>(scene.nodes.size()) - 1;
    scene.lights.pop_back();
    scene.nodes.pop_back();
    std::erase(scene.roots, node);
    std::erase(scene.lightNodes, node);
    log(LogLevel::info, "{}: lit by the environment {} instead of Lucent's default sun", scene.source,
        environment.name);
  } else if (scene.lights.empty()) {
    log(LogLevel::info, "{}: the file brings no light: lit by the environment {}", scene.source, environment.name);
  }
  scene.environment = std::move(environment);
}

glm::vec3 environmentRadiance(const Environment& environment, glm::vec3 d) {
  if (!environment.present()) return glm::vec3(0.0f);
  glm::vec2 uv = gpu::environmentUv(d);
  int w = environment.width, h = environment.height;
  float x = uv.x * static_cast<float>(w) - 0.5f, y = uv.y * static_cast<float>(h) - 0.5f;
  float fx = std::floor(x), fy = std::floor(y);
  float tx = x - fx, ty = y - fy;
  auto texel = [&](int i, int j) {
    i = ((i % w) + w) % w;  // around in longitude
    j = std::clamp(j, 0, h - 1);
    const float* p = &environment.rgb[(static_cast<size_t>(j) * static_cast<size_t>(w) + static_cast<size_t>(i)) * 3];
    return glm::vec3(p[0], p[1], p[2]);
  };
  int i = static_cast<int>(fx), j = static_cast<int>(fy);
  return glm::mix(glm::mix(texel(i, j), texel(i + 1, j), tx), glm::mix(texel(i, j + 1), texel(i + 1, j + 1), tx), ty);
}

}  // namespace lucent
