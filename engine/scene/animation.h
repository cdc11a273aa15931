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

// A morph weights channel's weights at `time` (weightCount of them), interpolated as sampleChannel does.
std::vector<float> sampleWeights(const AnimationChannel& channel, float time);

// World transforms of every node of the displayed scene (indexed like scene.nodes; nodes outside it keep theirs)
// with animation `animation`'s channels applied at `time`; the other nodes stand as loaded.
std::vector<glm::mat4> animatedWorlds(const Scene& scene, int animation, float time);

// The morph target weights of every node at `time` of `animation`: those its channels animate, else empty (the
// node's own weights, else its mesh's).
std::vector<std::vector<float>> animatedWeights(const Scene& scene, int animation, float time);

// A deformed mesh node's vertices (Scene::deformedNodes; its mesh's primitives one after another) posed by the
// world transforms `worlds` of every node and the morph target weights `weights` (per node, empty for the
// defaults; or no entries at all): restVertices moved by the weighted morph targets, then by the skin's joint
// matrices (each joint's world transform times its inverse bind matrix), in the node's own space, so that its world
// transform places them as the joints do (glTF ignores a skinned node's own transform). Normals and tangents
// follow.
std::vector<Vertex> deformedVertices(const Scene& scene, int node, const std::vector<glm::mat4>& worlds,
                                     const std::vector<std::vector<float>>& weights);
// Writes them into scene.vertices and the primitives' bounds, for every deformed node.
void deformMeshes(Scene& scene, const std::vector<glm::mat4>& worlds, const std::vector<std::vector<float>>& weights);

// Poses the scene itself at `time` of `animation`: every node's local and world transform (cameras and lights move
// with their nodes) and the deformed meshes' vertices. scene.bounds already holds every key time's pose.
void poseScene(Scene& scene, int animation, float time);

}  // namespace lucent
