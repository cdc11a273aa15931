#include "ui/camera_controller.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace lucent {

glm::vec3 CameraController::forward() const {
  return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 CameraController::right() const { return {std::cos(yaw), 0.0f, -std::sin(yaw)}; }

void CameraController::fromView(const CameraView& view, float sceneRadius) {
  position = view.position;
  glm::vec3 f = glm::normalize(view.forward);
  pitch = std::asin(std::clamp(f.y, -1.0f, 1.0f));
  yaw = std::atan2(-f.x, -f.z);
  target = position + f * std::max(sceneRadius, 0.1f);
  speed = std::max(sceneRadius * 0.5f, 0.1f);
  znear = std::max(sceneRadius * 1e-4f, 1e-4f);
}

void CameraController::move(glm::vec3 d) {
  if (mode == Mode::fly) {
    position += right() * d.x + glm::vec3(0, 1, 0) * d.y + forward() * d.z;
    target += right() * d.x + glm::vec3(0, 1, 0) * d.y + forward() * d.z;
  } else {
    float distance = std::max(glm::length(position - target) - d.z, 1e-3f);
    target += right() * d.x + glm::vec3(0, 1, 0) * d.y;
    position = target - forward() * distance;
  }
}

void CameraController::turn(float dyaw, float dpitch) {
  const float limit = 89.0f * 3.14159265f / 180.0f;
  float distance = glm::length(position - target);
  yaw += dyaw;
  pitch = std::clamp(pitch + dpitch, -limit, limit);
  if (mode == Mode::orbit)
    position = target - forward() * distance;
  else
    target = position + forward() * distance;
}

CameraView CameraController::view(float aspect) const {
  CameraView v;
  v.position = position;
  v.forward = forward();
  v.view = glm::lookAt(position, position + v.forward, glm::vec3(0, 1, 0));
  v.projection = perspectiveReversed(yfov, aspect, znear, 0.0f);
  return v;
}

}  // namespace lucent
