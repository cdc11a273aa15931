// Plays one of a scene's animations on a renderer (the viewer's playback, `lucent bench` sweeps with "animation"):
// the time moves on by the seconds given times the speed, looping over the animation's keys, and each apply()
// hands the renderer only what changed since the last: mesh nodes whose world transform moved (setNodeWorld) and
// the deformed meshes' posed vertices (updateNodeVertices), so only the voxels of their old and new bounds are
// voxelized again.
#pragma once

#include <vector>

#include "render/renderer.h"
#include "scene/scene.h"

namespace lucent {

class AnimationPlayer {
 public:
  // `scene` is the one the renderer draws: the player writes its deformed meshes' vertices.
  explicit AnimationPlayer(Scene& scene);

  int animation = 0;  // into scene.animations
  float time = 0.0f;  // seconds
  float speed = 1.0f;
  bool playing = false;

  bool hasAnimations() const { return !scene_.animations.empty(); }
  const Animation& current() const { return scene_.animations[static_cast<size_t>(animation)]; }
  void select(int index);        // another animation, from its start
  void advance(double seconds);  // when playing
  void apply(Renderer& renderer);

 private:
  Scene& scene_;
  std::vector<glm::mat4> posed_;  // every node's world transform as the renderer has it
  int posedAnimation_ = -1;       // what the renderer shows (-1: the scene as loaded)
  float posedTime_ = 0.0f;
};

}  // namespace lucent
