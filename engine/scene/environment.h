// Environment maps (Scene::environment): reading one from an HDR image, attaching it to a scene, and its radiance in
// a direction as the reference tracer reads it.
#pragma once

#include <filesystem>
#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lucent {

// Reads an equirectangular radiance image (.exr or Radiance .hdr, linear). Refuses, naming the file, an image that
// cannot be read, is larger than 16384 x 8192, or holds a negative or non-finite value (one line with the first
// such texel); warns when it is not twice as wide as high (the mapping then stretches it).
Environment loadEnvironment(const std::filesystem::path& path);

// Sets `scene`'s environment; the loader's default sun (a file without light) gives way to it, and one line says so.
void setEnvironment(Scene& scene, Environment environment);

// The environment's radiance arriving from unit direction `d` (bilinear between texel centres, wrapping around in
// longitude, clamped at the poles): what the shaders' textureLod(..., 0) returns, in float.
glm::vec3 environmentRadiance(const Environment& environment, glm::vec3 d);

}  // namespace lucent
