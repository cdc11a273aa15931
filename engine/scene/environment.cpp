#include "scene/environment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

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

void setSkyOfSun(Scene& scene) {
  for (int index : scene.lightNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(index)];
    const Light& light = scene.lights[static_cast<size_t>(node.light)];
    if (light.type != LightType::directional) continue;
    glm::vec3 towardsSun = glm::normalize(glm::vec3(node.world[2]));
    if (!(towardsSun.y > 0.0f))
      fail("{}: its sun '{}' is below the horizon (elevation {:.1f} degrees): no daylight sky", scene.source,
           light.name, glm::degrees(std::asin(std::clamp(towardsSun.y, -1.0f, 1.0f))));
    scene.environment = skyEnvironment(towardsSun, light.intensity);
    scene.environment.name = fmt::format("the clear sky of '{}'", light.name);
    return;
  }
  fail("{}: the scene has no directional light for a sky to belong to", scene.source);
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

namespace {

// Perez et al.'s all-weather distribution: the sky's value at zenith angle theta and angle gamma from the sun,
// relative to the zenith's, from five coefficients.
struct Perez {
  double a, b, c, d, e;
  double operator()(double cosTheta, double gamma) const {
    double cosGamma = std::cos(gamma);
    return (1.0 + a * std::exp(b / std::max(cosTheta, 1e-3))) *
           (1.0 + c * std::exp(d * gamma) + e * cosGamma * cosGamma);
  }
};

}  // namespace

Environment skyEnvironment(glm::vec3 towardsSun, float sunIlluminance, float turbidity, int width) {
  const double t = turbidity;
  glm::dvec3 sun = glm::normalize(glm::dvec3(towardsSun));
  double thetaSun = std::acos(std::clamp(sun.y, 0.0, 1.0));
  // Preetham et al., appendix A.2: the distributions' coefficients of luminance Y and chromaticities x, y.
  Perez luminance{0.1787 * t - 1.4630, -0.3554 * t + 0.4275, -0.0227 * t + 5.3251, 0.1206 * t - 2.5771,
                  -0.0670 * t + 0.3703};
  Perez chromaX{-0.0193 * t - 0.2592, -0.0665 * t + 0.0008, -0.0004 * t + 0.2125, -0.0641 * t - 0.8989,
                -0.0033 * t + 0.0452};
  Perez chromaY{-0.0167 * t - 0.2608, -0.0950 * t + 0.0092, -0.0079 * t + 0.2102, -0.0441 * t - 1.6537,
                -0.0109 * t + 0.0529};
  // The zenith's values (appendix A.2): luminance from the sun's elevation, chromaticities as cubics in its angle.
  double chi = (4.0 / 9.0 - t / 120.0) * (std::numbers::pi - 2.0 * thetaSun);
  double zenithY = (4.0453 * t - 4.9710) * std::tan(chi) - 0.2155 * t + 2.4192;
  double s1 = thetaSun, s2 = s1 * s1, s3 = s2 * s1, t2 = t * t;
  double zenithX = t2 * (0.00166 * s3 - 0.00375 * s2 + 0.00209 * s1) +
                   t * (-0.02903 * s3 + 0.06377 * s2 - 0.03202 * s1 + 0.00394) +
                   (0.11693 * s3 - 0.21196 * s2 + 0.06052 * s1 + 0.25886);
  double zenithYc = t2 * (0.00275 * s3 - 0.00610 * s2 + 0.00317 * s1) +
                    t * (-0.04214 * s3 + 0.08970 * s2 - 0.04153 * s1 + 0.00516) +
                    (0.15346 * s3 - 0.26756 * s2 + 0.06670 * s1 + 0.26688);
  auto skyRgb = [&](glm::dvec3 d) {
    double cosTheta = d.y, gamma = std::acos(std::clamp(glm::dot(d, sun), -1.0, 1.0));
    double Y = zenithY * luminance(cosTheta, gamma) / luminance(1.0, thetaSun);
    double x = zenithX * chromaX(cosTheta, gamma) / chromaX(1.0, thetaSun);
    double y = zenithYc * chromaY(cosTheta, gamma) / chromaY(1.0, thetaSun);
    glm::dvec3 xyz(x / y * Y, Y, (1.0 - x - y) / y * Y);                       // CIE xyY to XYZ
    glm::dvec3 rgb(3.2404542 * xyz.x - 1.5371385 * xyz.y - 0.4985314 * xyz.z,  // XYZ to linear Rec. 709 (D65)
                   -0.9692660 * xyz.x + 1.8760108 * xyz.y + 0.0415560 * xyz.z,
                   0.0556434 * xyz.x - 0.2040259 * xyz.y + 1.0572252 * xyz.z);
    return glm::max(rgb, glm::dvec3(0.0));
  };

  Environment e;
  e.name = "Lucent's sky";
  e.width = std::max(width, 4);
  e.height = e.width / 2;
  e.rgb.resize(static_cast<size_t>(e.width) * static_cast<size_t>(e.height) * 3);
  // Texel centres' directions (the inverse of environmentUv), the sky above the horizon, and its illuminance on a
  // horizontal surface (each texel's solid angle: 2 pi / width x pi / height x sin(polar angle)).
  std::vector<glm::dvec3> sky(static_cast<size_t>(e.width) * static_cast<size_t>(e.height), glm::dvec3(0.0));
  double illuminance = 0.0;
  for (int row = 0; row < e.height; ++row) {
    double polar = (row + 0.5) / e.height * std::numbers::pi;
    if (polar >= std::numbers::pi / 2) break;
    double solidAngle = (2.0 * std::numbers::pi / e.width) * (std::numbers::pi / e.height) * std::sin(polar);
    for (int column = 0; column < e.width; ++column) {
      double azimuth = ((column + 0.5) / e.width - 0.5) * 2.0 * std::numbers::pi;  // atan(d.x, -d.z)
      glm::dvec3 d(std::sin(polar) * std::sin(azimuth), std::cos(polar), -std::sin(polar) * std::cos(azimuth));
      glm::dvec3 rgb = skyRgb(d);
      sky[static_cast<size_t>(row) * static_cast<size_t>(e.width) + static_cast<size_t>(column)] = rgb;
      illuminance += (0.2126 * rgb.x + 0.7152 * rgb.y + 0.0722 * rgb.z) * d.y * solidAngle;
    }
  }
  double sunHorizontal = sunIlluminance * std::max(sun.y, 0.0);
  double scale = illuminance > 0.0 ? 0.2 * sunHorizontal / illuminance : 0.0;
  double ground = 0.2 * (sunHorizontal + 0.2 * sunHorizontal) / std::numbers::pi;  // Lambert, albedo 0.2
  for (size_t i = 0; i < sky.size(); ++i) {
    bool below = i / static_cast<size_t>(e.width) >= static_cast<size_t>(e.height) / 2;
    glm::dvec3 rgb = below ? glm::dvec3(ground) : sky[i] * scale;
    for (int c = 0; c < 3; ++c) e.rgb[i * 3 + static_cast<size_t>(c)] = static_cast<float>(rgb[c]);
  }
  return e;
}

}  // namespace lucent
