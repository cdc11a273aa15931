#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace lucent {

glm::mat4 perspectiveReversed(float yfov, float aspect, float znear, float zfar) {
  float f = 1.0f / std::tan(0.5f * yfov);
  glm::mat4 m(0.0f);
  m[0][0] = f / aspect;
  m[1][1] = f;
  m[2][3] = -1.0f;  // w_clip = -z_view
  // depth = (A z + B) / -z with depth(-near) = 1, depth(-far) = 0.
  if (zfar > 0.0f) {
    m[2][2] = znear / (zfar - znear);
    m[3][2] = znear * zfar / (zfar - znear);
  } else {
    m[2][2] = 0.0f;
    m[3][2] = znear;
  }
  return m;
}

glm::mat4 orthographicReversed(float halfWidth, float halfHeight, float znear, float zfar) {
  glm::mat4 m(1.0f);
  m[0][0] = 1.0f / halfWidth;
  m[1][1] = 1.0f / halfHeight;
  m[2][2] = 1.0f / (zfar - znear);  // depth = (z + far) / (far - near): 1 at -near, 0 at -far
  m[3][2] = zfar / (zfar - znear);
  return m;
}

CameraView framingCamera(const Scene& scene, float viewportAspect) {
  CameraView out;
  glm::vec3 center = scene.bounds.empty() ? glm::vec3(0.0f) : scene.bounds.center();
  float radius = scene.bounds.empty() ? 1.0f : std::max(0.5f * glm::length(scene.bounds.extent()), 1e-4f);
  // The sphere fits the narrower field of view: the vertical one, or the horizontal one of a portrait viewport.
  float halfFit =
      std::min(0.5f * kFramingYfov, std::atan(std::tan(0.5f * kFramingYfov) * std::max(viewportAspect, 1e-3f)));
  float distance = radius / std::sin(halfFit) * 1.05f;
  const float azimuth = glm::radians(45.0f), elevation = glm::radians(30.0f);
  glm::vec3 towardsCamera(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                          std::cos(azimuth) * std::cos(elevation));
  out.position = center + towardsCamera * distance;
  out.forward = -towardsCamera;
  out.view = glm::lookAt(out.position, center, glm::vec3(0, 1, 0));
  out.projection =
      perspectiveReversed(kFramingYfov, viewportAspect, std::max(distance - radius, radius * 1e-3f) * 0.5f, 0.0f);
  return out;
}

CameraView sceneCamera(const Scene& scene, int index, float viewportAspect) {
  CameraView out;
  if (index >= static_cast<int>(scene.cameraNodes.size()))
    fail("{}: camera {} requested, but the scene has {} camera(s)", scene.source, index, scene.cameraNodes.size());
  if (index < 0 && !scene.cameraNodes.empty()) index = 0;
  if (index < 0) return framingCamera(scene, viewportAspect);
  const Node& node = scene.nodes[static_cast<size_t>(scene.cameraNodes[static_cast<size_t>(index)])];
  const Camera& camera = scene.cameras[static_cast<size_t>(node.camera)];
  // glTF cameras look down their local -Z; remove any scale from the node's world matrix.
  glm::mat4 world = node.world;
  for (int c = 0; c < 3; ++c) world[c] = glm::vec4(glm::normalize(glm::vec3(world[c])), 0.0f);
  out.view = glm::inverse(world);
  out.position = glm::vec3(world[3]);
  out.forward = -glm::vec3(world[2]);
  if (camera.perspective) {
    out.projection = perspectiveReversed(camera.yfov, viewportAspect, camera.znear, camera.zfar);
  } else {
    out.orthographic = true;
    out.projection = orthographicReversed(camera.xmag, camera.ymag, camera.znear, camera.zfar);
  }
  return out;
}

}  // namespace lucent
