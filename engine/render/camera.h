// Camera matrices with reversed depth (near -> 1, far -> 0, GL_ZERO_TO_ONE clip control, GREATER depth test):
// float depth then keeps its precision across the whole range, so a 1e-3 near plane with a 1e5 (or infinite)
// far plane still resolves depth.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lucent {

struct CameraView {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 position{0.0f};
  glm::vec3 forward{0.0f, 0.0f, -1.0f};
  bool orthographic = false;
};

// Reversed-depth projections; zfar == 0 gives an infinite far plane.
glm::mat4 perspectiveReversed(float yfov, float aspect, float znear, float zfar);
glm::mat4 orthographicReversed(float halfWidth, float halfHeight, float znear, float zfar);

// The view through scene.cameraNodes[index], or framingCamera when index < 0 and the scene has no camera. Throws
// Error when index is out of range.
CameraView sceneCamera(const Scene& scene, int index, float viewportAspect);

// What glTF viewers show of a file without a camera: the scene's bounding sphere, whole, from a three-quarter view
// above (45 degrees round from +Z towards +X, 30 degrees above the horizon, +Y up), so a model lying in the XZ plane
// is not seen edge-on. The vertical field of view is kFramingYfov; the sphere fits the narrower of the two.
constexpr float kFramingYfov = 0.8f;
CameraView framingCamera(const Scene& scene, float viewportAspect);

}  // namespace lucent
