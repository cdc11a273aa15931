// Playing glTF animations: a channel's value at a time (step, linear with spherical interpolation of rotations,
// cubic Hermite splines), and every node's world transform with an animation's channels applied. Plain CPU code: the
// viewer moves the renderer's mesh nodes to these transforms (Renderer::setNodeWorld, which re-voxelizes only what
// they left and entered); `lucent render --time` poses the scene before rendering it.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "scene/scene.h"

namespace lucent {

// The channel's value at `time` seconds (glTF 2.0, 3.11 and Appendix C): before the first key the first value,
// after the last the last. Rotations come back normalized.
glm::vec4 sampleChannel(const AnimationChannel& channel, float time);

// World transforms of every node of the displayed scene (indexed like scene.nodes; nodes outside it keep theirs)
// with animation `animation`'s channels applied at `time`; the other nodes stand as loaded.
std::vector<glm::mat4> animatedWorlds(const Scene& scene, int animation, float time);

// Poses the scene itself at `time` of `animation`: every node's local and world transform (cameras and lights move
// with their nodes). scene.bounds already holds every key time's pose.
void poseScene(Scene& scene, int animation, float time);

}  // namespace lucent
