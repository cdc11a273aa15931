#include "ui/camera_controller.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

namespace lucent {
namespace {

TEST(CameraController, TakesOverASceneCameraPose) {
  CameraView scene;
  scene.position = {1, 2, 3};
  scene.forward = glm::normalize(glm::vec3(-1, -0.5f, -2));
  scene.view = glm::lookAt(scene.position, scene.position + scene.forward, glm::vec3(0, 1, 0));
  CameraController c;
  c.fromView(scene, 5.0f);
  CameraView view = c.view(1.0f);
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) EXPECT_NEAR(view.view[col][row], scene.view[col][row], 1e-5f);
}

TEST(CameraController, FlyMovesAlongItsAxesAndOrbitKeepsItsDistance) {
  CameraController c;
  c.position = {0, 0, 5};
  c.target = {0, 0, 0};
  c.move({1, 0, 2});  // fly: 1 m right (+X), 2 m forward (-Z)
  EXPECT_NEAR(glm::length(c.position - glm::vec3(1, 0, 3)), 0.0f, 1e-6f);
  c.mode = CameraController::Mode::orbit;
  c.target = {0, 0, 0};
  c.position = {0, 0, 5};
  c.yaw = c.pitch = 0;
  c.turn(glm::radians(90.0f), 0.0f);  // a quarter turn about the target
  EXPECT_NEAR(glm::length(c.position), 5.0f, 1e-5f);
  EXPECT_NEAR(glm::length(c.position - glm::vec3(5, 0, 0)), 0.0f, 1e-4f);
  c.turn(0.0f, glm::radians(120.0f));  // pitch is clamped short of the pole
  EXPECT_LT(c.pitch, glm::radians(89.5f));
}

}  // namespace
}  // namespace lucent
