// The viewer's free camera: fly (position + yaw/pitch, WASD/QE and mouse look) or orbit (around a target point).
// Pure math, no GL or GLFW, so it is unit-tested.
#pragma once

#include "render/camera.h"

namespace lucent {

struct CameraController {
  enum class Mode { fly, orbit } mode = Mode::fly;
  glm::vec3 position{0.0f, 0.0f, 3.0f};
  float yaw = 0.0f;        // radians about +Y; 0 looks down -Z
  float pitch = 0.0f;      // radians, clamped to +-89 degrees
  glm::vec3 target{0.0f};  // orbit centre
  float yfov = 0.8f;
  float znear = 0.01f;
  float speed = 1.0f;  // metres per second in fly mode

  glm::vec3 forward() const;
  glm::vec3 right() const;
  void fromView(const CameraView& view, float sceneRadius);  // take over a scene camera's pose
  void move(glm::vec3 rightUpForward);                       // metres, camera-relative (fly); zoom (orbit: z)
  void turn(float yawRadians, float pitchRadians);           // look (fly) or rotate about the target (orbit)
  CameraView view(float aspect) const;
};

}  // namespace lucent
