#include "render/animation_player.h"

#include <cmath>

#include "scene/animation.h"

namespace lucent {

AnimationPlayer::AnimationPlayer(Scene& scene) : scene_(scene) {
  for (const Node& node : scene.nodes) posed_.push_back(node.world);
  if (hasAnimations()) time = scene.animations[0].start;
  playing = hasAnimations();
}

void AnimationPlayer::select(int index) {
  if (index < 0 || static_cast<size_t>(index) >= scene_.animations.size()) return;
  animation = index;
  time = current().start;
}

void AnimationPlayer::advance(double seconds) {
  if (!playing || !hasAnimations()) return;
  const Animation& a = current();
  float length = a.end - a.start;
  time += static_cast<float>(seconds) * speed;
  time = length > 0.0f ? a.start + std::fmod(std::fmod(time - a.start, length) + length, length) : a.start;
}

void AnimationPlayer::apply(Renderer& renderer) {
  if (!hasAnimations() || (animation == posedAnimation_ && time == posedTime_)) return;
  posedAnimation_ = animation, posedTime_ = time;
  std::vector<glm::mat4> worlds = animatedWorlds(scene_, animation, time);
  for (int node : scene_.meshNodes)
    if (worlds[static_cast<size_t>(node)] != posed_[static_cast<size_t>(node)])
      renderer.setNodeWorld(node, posed_[static_cast<size_t>(node)] = worlds[static_cast<size_t>(node)]);
  if (scene_.deformedNodes.empty()) return;
  deformMeshes(scene_, worlds, animatedWeights(scene_, animation, time));
  for (int node : scene_.deformedNodes) renderer.updateNodeVertices(node);
}

}  // namespace lucent
