#include "render/lights.h"

#include <fmt/format.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <string_view>

#include "core/log.h"
#include "glsl/shared/bindings.h"
#include "passes/pass.h"
#include "render/camera.h"
#include "render/frame_graph.h"
#include "render/gpu_light.h"

namespace lucent {
namespace {

// lights.randomCount point lights, uniformly inside the scene's bounds, with random colours; the same seed gives the
// same lights (std::mt19937 and the uniform distributions below are fully specified for a given seed... except
// std::uniform_real_distribution, which is implementation-defined: Lucent is built with one standard library).
void appendRandomLights(const Scene& scene, const LightSettings& s, std::vector<gpu::GpuLight>& lights) {
  if (s.randomCount <= 0) return;
  Bounds b = scene.bounds;
  if (b.empty()) b.extend(glm::vec3(-1.0f)), b.extend(glm::vec3(1.0f));
  std::mt19937 random(static_cast<uint32_t>(s.randomSeed));
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  lights.reserve(lights.size() + static_cast<size_t>(s.randomCount));
  for (int i = 0; i < s.randomCount; ++i) {
    gpu::GpuLight g{};
    glm::vec3 p = b.min + glm::vec3(unit(random), unit(random), unit(random)) * b.extent();
    glm::vec3 color(unit(random), unit(random), unit(random));
    color /= std::max({color.x, color.y, color.z, 1e-3f});
    g.positionRange = glm::vec4(p, s.randomRange);
    g.directionType = glm::vec4(0.0f, 0.0f, -1.0f, static_cast<float>(LightType::point));
    g.color = glm::vec4(color * s.randomIntensity, 0.0f);
    g.spotShadow = glm::vec4(1.0f, 0.0f, -1.0f, 0.0f);
    lights.push_back(g);
  }
}

}  // namespace

SceneLights buildLights(const Scene& scene, const Settings& settings) {
  SceneLights out;
  std::vector<gpu::GpuLight>& lights = out.lights;
  ShadowViews& shadows = out.shadows;
  glm::vec3 center = scene.bounds.empty() ? glm::vec3(0.0f) : scene.bounds.center();
  float radius = scene.bounds.empty() ? 1.0f : std::max(0.5f * glm::length(scene.bounds.extent()), 1e-4f);
  int resolution = settings.shadow.resolution;
  int shadowed = 0;
  for (int nodeIndex : scene.lightNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(nodeIndex)];
    const Light& light = scene.lights[static_cast<size_t>(node.light)];
    gpu::GpuLight g = encodeLight(light, node.world);
    glm::vec3 position(g.positionRange), direction(g.directionType);
    if (settings.shadow.enabled && shadowed < settings.shadow.maxShadowedLights && !scene.bounds.empty()) {
      ++shadowed;
      g.spotShadow.z = static_cast<float>(shadows.views.size());
      shadows.layersPerLight.push_back(light.type == LightType::point ? 6 : 1);
      auto perspectiveView = [&](glm::vec3 forward, float fov) {
        glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        // Near plane: 1/1000 of the far distance, so depth resolution is spent where receivers are.
        float farthest = glm::length(position - center) + radius;
        float zfar = light.range > 0.0f ? std::min(light.range, farthest) : farthest;
        float znear = std::max(zfar * 1e-3f, 1e-4f);
        gpu::GpuShadowView view{};
        view.viewProjection =
            perspectiveReversed(fov, 1.0f, znear, zfar) * glm::lookAt(position, position + forward, up);
        view.params = glm::vec4(2.0f * std::tan(0.5f * fov) / static_cast<float>(resolution), 1.0f, 0.0f, 0.0f);
        shadows.views.push_back(view);
      };
      if (light.type == LightType::directional) {
        glm::vec3 up = std::abs(direction.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 eye = center - direction * (2.0f * radius);
        gpu::GpuShadowView view{};
        view.viewProjection =
            orthographicReversed(radius, radius, radius * 0.5f, radius * 3.5f) * glm::lookAt(eye, center, up);
        view.params = glm::vec4(2.0f * radius / static_cast<float>(resolution), 0.0f, 0.0f, 0.0f);
        shadows.views.push_back(view);
      } else if (light.type == LightType::spot) {
        perspectiveView(direction, std::min(2.0f * light.outerConeAngle + 0.05f, 3.0f));
      } else {
        // Cube faces in the order shadowLayer() (glsl/lib/shadows.glsl) selects them; slightly over 90 degrees so
        // PCF taps near a face edge stay inside that face.
        const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const glm::vec3& axis : axes) perspectiveView(axis, 1.5707964f * 1.04f);
      }
    }
    lights.push_back(g);
  }
  appendRandomLights(scene, settings.lights, lights);
  // llvmpipe ends an invocation's loops after 65,535 iterations in all (Mesa's LP_MAX_TGSI_LOOP_ITERATIONS), without
  // an error: a pixel that loops over more lights than that is missing the rest. The light grid's passes bound
  // their loops below it; shading loops over a pixel's lights cannot.
  const char* glRenderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (lights.size() > 65535 && glRenderer && std::string_view(glRenderer).find("llvmpipe") != std::string_view::npos)
    log(LogLevel::warning,
        "{} lights: llvmpipe stops a shader's loops after 65,535 iterations, so pixels that loop over more lights "
        "(brute force, lists that overflow) miss some on this driver",
        lights.size());

  shadows.resolution = shadows.views.empty() ? 0 : resolution;
  static const gpu::GpuShadowView noView{};
  shadows.viewBuffer =
      shadows.views.empty()
          ? gl::Buffer("shadow views", sizeof(noView), &noView, 0)
          : gl::Buffer("shadow views", shadows.views.size() * sizeof(gpu::GpuShadowView), shadows.views.data(), 0);
  shadows.compareSampler = gl::Sampler("shadow comparison");
  shadows.compareSampler.set(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  shadows.compareSampler.set(GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
  shadows.compareSampler.set(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  shadows.compareSampler.set(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  shadows.compareSampler.set(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  shadows.compareSampler.set(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  shadows.none = gl::Texture("no shadow maps", {GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, 1, 1, 1, 1});
  return out;
}

bool lightsChanged(const Settings& a, const Settings& b) {
  const ShadowSettings &x = a.shadow, &y = b.shadow;
  const LightSettings &p = a.lights, &q = b.lights;
  return x.enabled != y.enabled || x.resolution != y.resolution || x.maxShadowedLights != y.maxShadowedLights ||
         p.randomCount != q.randomCount || p.randomSeed != q.randomSeed || p.randomRange != q.randomRange ||
         p.randomIntensity != q.randomIntensity;
}

bool hasShadowMaps(const Frame& frame) { return frame.settings.shadow.enabled && !frame.shadows.views.empty(); }

void bindShadowMaps(const Frame& frame) {
  bool maps = frame.resources.has(Res::shadowMaps);
  glBindTextureUnit(LUCENT_TEX_SHADOW_MAPS,
                    maps ? frame.resources.texture(Res::shadowMaps).get() : frame.shadows.none.get());
  glBindSampler(LUCENT_TEX_SHADOW_MAPS, frame.shadows.compareSampler.get());
}

}  // namespace lucent
