// The one encoding of a scene light for the GPU (glsl/shared/types.h GpuLight), used by the renderer's light list and
// by the reference tracer, which evaluates lights with the same shared code (glsl/shared/lights.h).
#pragma once

#include <algorithm>
#include <cmath>

#include "glsl/shared/types.h"
#include "scene/scene.h"

namespace lucent {

// A light at a node's world transform (lights shine down their local -Z); no shadow layer (spotShadow.z = -1).
inline gpu::GpuLight encodeLight(const Light& light, const glm::mat4& world) {
  gpu::GpuLight g{};
  glm::vec3 position(world[3]);
  glm::vec3 direction = glm::normalize(-glm::vec3(world[2]));
  g.positionRange = glm::vec4(position, light.range);
  g.directionType = glm::vec4(direction, static_cast<float>(light.type));
  g.color = glm::vec4(light.color * light.intensity, 0.0f);
  // glTF's smooth spot cone: clamp(cos * scale + offset, 0, 1)^2 between the outer and inner angles.
  float cosOuter = std::cos(light.outerConeAngle), cosInner = std::cos(light.innerConeAngle);
  float scale = 1.0f / std::max(cosInner - cosOuter, 1e-4f);
  g.spotShadow = glm::vec4(scale, -cosOuter * scale, -1.0f, 0.0f);
  return g;
}

}  // namespace lucent
