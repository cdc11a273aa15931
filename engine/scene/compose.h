// Scenes made of scenes: another file's scene placed into this one (a model walking through Sponza for a benchmark,
// props in a room), with its meshes, materials, textures, lights, cameras, skins and animations.
#pragma once

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace lucent {

// Adds `other`'s displayed nodes under one new root node whose transform is `place`; everything they refer to is
// appended with its indices shifted. The scene keeps its own name, source and environment; its bounds grow by the
// placed scene's (which already hold its animations' poses).
void addScene(Scene& scene, const Scene& other, const glm::mat4& place);

}  // namespace lucent
