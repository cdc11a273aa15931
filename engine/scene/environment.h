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

// A clear sky for a sun in unit direction `towardsSun` (above the horizon) whose illuminance on a surface facing it
// is `sunIlluminance` (lux): Preetham, Shirley and Smits' analytic daylight model ("A Practical Analytic Model for
// Daylight", 1999) at turbidity `turbidity`, its luminance and chromaticity as the Perez distributions about the
// zenith values, in linear Rec. 709; scaled so that the sky lights a horizontal surface with a fifth of what the sun
// gives it (the model's absolute scale belongs to its own sun, not to the scene's); below the horizon a grey ground
// of albedo 0.2 lit by both. The sun's disc is not in the map: the sun stays the scene's directional light.
// `width` x width / 2 texels.
Environment skyEnvironment(glm::vec3 towardsSun, float sunIlluminance, float turbidity = 3.0f, int width = 256);

// Lights `scene` with the clear sky of its own sun: skyEnvironment for its first directional light (towards the light:
// its node's +Z axis; its intensity as the sun's illuminance), in place of any environment. Refuses, naming the
// scene, one without a directional light or whose sun is below the horizon.
void setSkyOfSun(Scene& scene);

// The environment's radiance arriving from unit direction `d` (bilinear between texel centres, wrapping around in
// longitude, clamped at the poles): what the shaders' textureLod(..., 0) returns, in float.
glm::vec3 environmentRadiance(const Environment& environment, glm::vec3 d);

}  // namespace lucent
