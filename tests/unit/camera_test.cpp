#include "render/camera.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"

namespace lucent {
namespace {

float depthOf(const glm::mat4& projection, float viewZ) {
  glm::vec4 clip = projection * glm::vec4(0.0f, 0.0f, viewZ, 1.0f);
  return clip.z / clip.w;
}

TEST(Camera, ReversedPerspectiveMapsNearToOneAndFarToZero) {
  glm::mat4 p = perspectiveReversed(1.0f, 1.5f, 0.1f, 100.0f);
  EXPECT_NEAR(depthOf(p, -0.1f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthOf(p, -100.0f), 0.0f, 1e-6f);
  // Analytic: depth = n (f - d) / (d (f - n)) for distance d.
  float d = 7.0f;
  EXPECT_NEAR(depthOf(p, -d), 0.1f * (100.0f - d) / (d * 99.9f), 1e-6f);
}

TEST(Camera, InfiniteFarPlaneIsNearOverDistance) {
  glm::mat4 p = perspectiveReversed(1.0f, 1.0f, 0.05f, 0.0f);
  for (float d : {0.05f, 1.0f, 1e3f, 1e7f}) EXPECT_NEAR(depthOf(p, -d), 0.05f / d, 1e-7f * (1.0f + 0.05f / d));
}

TEST(Camera, ExtremeNearFarStillSeparatesDistantSurfaces) {
  // near 1e-3, far 1e5: with reversed float depth two surfaces 1 m apart at 9e4 m must still get different depths
  // (conventional [0,1] depth would round both to 1.0f).
  glm::mat4 p = perspectiveReversed(1.0f, 1.0f, 1e-3f, 1e5f);
  EXPECT_GT(depthOf(p, -9.0e4f), depthOf(p, -9.0e4f - 1.0f));
  EXPECT_GT(depthOf(p, -1e-3f - 1e-6f), depthOf(p, -1e-3f - 2e-6f));
}

TEST(Camera, ReversedOrthographic) {
  glm::mat4 p = orthographicReversed(2.0f, 1.0f, 0.5f, 10.0f);
  EXPECT_NEAR(depthOf(p, -0.5f), 1.0f, 1e-6f);
  EXPECT_NEAR(depthOf(p, -10.0f), 0.0f, 1e-6f);
  glm::vec4 corner = p * glm::vec4(2.0f, 1.0f, -3.0f, 1.0f);
  EXPECT_NEAR(corner.x, 1.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 1.0f, 1e-6f);
}

TEST(Camera, SceneCameraUsesNodeTransform) {
  Scene scene;
  scene.cameras.push_back(Camera{});
  Node node;
  node.camera = 0;
  node.world = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  scene.nodes.push_back(node);
  scene.cameraNodes.push_back(0);
  CameraView view = sceneCamera(scene, 0, 1.0f);
  EXPECT_EQ(view.position, glm::vec3(1, 2, 3));
  glm::vec4 origin = view.view * glm::vec4(1, 2, 3, 1);
  EXPECT_NEAR(glm::length(glm::vec3(origin)), 0.0f, 1e-6f);
  EXPECT_THROW(sceneCamera(scene, 1, 1.0f), Error);
}

TEST(Camera, FramingCameraSeesTheWholeBounds) {
  Scene scene;
  scene.bounds.extend(glm::vec3(-10, -1, -3));
  scene.bounds.extend(glm::vec3(30, 5, 2));
  CameraView view = sceneCamera(scene, -1, 1.0f);
  glm::mat4 vp = view.projection * view.view;
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? 30 : -10, (corner & 2) ? 5 : -1, (corner & 4) ? 2 : -3);
    glm::vec4 clip = vp * glm::vec4(p, 1);
    EXPECT_GT(clip.w, 0.0f);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
    EXPECT_GT(clip.z / clip.w, 0.0f);
    EXPECT_LE(clip.z / clip.w, 1.0f);
  }
}

// A model lying in the XZ plane (the Khronos TwoSidedPlane) is seen from above, not edge-on, and still whole in a
// portrait viewport.
TEST(Camera, FramingCameraLooksDownAtAFlatModelFromAThreeQuarterView) {
  Scene scene;
  scene.bounds.extend(glm::vec3(-1, 0, -1));
  scene.bounds.extend(glm::vec3(1, 0, 1));
  for (float aspect : {1.0f, 0.5f, 2.0f}) {
    CameraView view = sceneCamera(scene, -1, aspect);
    EXPECT_NEAR(glm::degrees(std::asin(-view.forward.y)), 30.0f, 1e-3f);  // 30 degrees above the horizon
    EXPECT_NEAR(view.forward.x, view.forward.z, 1e-5f);                   // halfway between +X and +Z
    EXPECT_GT(view.position.x, 0.0f);
    EXPECT_GT(view.position.z, 0.0f);
    glm::mat4 vp = view.projection * view.view;
    float largest = 0;
    for (int corner = 0; corner < 4; ++corner) {
      glm::vec4 clip = vp * glm::vec4((corner & 1) ? 1 : -1, 0, (corner & 2) ? 1 : -1, 1);
      ASSERT_GT(clip.w, 0.0f);
      largest = std::max({largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
    }
    EXPECT_LE(largest, 1.0f) << "aspect " << aspect;
    EXPECT_GT(largest, 0.5f) << "aspect " << aspect << ": framed, not lost in the distance";
  }
}

}  // namespace
}  // namespace lucent
