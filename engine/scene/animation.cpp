#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

namespace lucent {

namespace {

glm::quat toQuat(const glm::vec4& q) { return glm::quat(q.w, q.x, q.y, q.z); }

// Spherical interpolation along the shorter arc (q and -q are the same rotation), linear where the two are so close
// that the sine of their angle loses its precision.
glm::vec4 slerp(const glm::vec4& a, glm::vec4 b, float t) {
  float cosine = glm::dot(a, b);
  if (cosine < 0.0f) b = -b, cosine = -cosine;
  if (cosine > 0.9995f) return glm::normalize(glm::mix(a, b, t));
  float angle = std::acos(cosine);
  return (std::sin((1.0f - t) * angle) * a + std::sin(t * angle) * b) / std::sin(angle);
}

glm::mat4 composeTrs(const glm::vec3& t, const glm::vec4& r, const glm::vec3& s) {
  return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(toQuat(r)) * glm::scale(glm::mat4(1.0f), s);
}

// The displayed scene's nodes, parents before their children.
std::vector<int> topDown(const Scene& scene) {
  std::vector<int> order, pending(scene.roots.rbegin(), scene.roots.rend());
  while (!pending.empty()) {
    int index = pending.back();
    pending.pop_back();
    order.push_back(index);
    const Node& node = scene.nodes[static_cast<size_t>(index)];
    pending.insert(pending.end(), node.children.rbegin(), node.children.rend());
  }
  return order;
}

// Every node's local transform with the animation's channels at `time` replacing their parts.
std::vector<glm::mat4> animatedLocals(const Scene& scene, int animation, float time) {
  std::vector<glm::mat4> locals(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) locals[i] = scene.nodes[i].local;
  if (animation < 0 || static_cast<size_t>(animation) >= scene.animations.size()) return locals;
  struct Trs {
    glm::vec3 t, s;
    glm::vec4 r;
  };
  std::vector<int> slot(scene.nodes.size(), -1);  // each animated node's entry in `posed`
  std::vector<std::pair<int, Trs>> posed;
  for (const AnimationChannel& channel : scene.animations[static_cast<size_t>(animation)].channels) {
    int& k = slot[static_cast<size_t>(channel.node)];
    if (k < 0) {
      const Node& node = scene.nodes[static_cast<size_t>(channel.node)];
      k = static_cast<int>(posed.size());
      posed.push_back({channel.node, Trs{node.translation, node.scale, node.rotation}});
    }
    Trs& trs = posed[static_cast<size_t>(k)].second;
    glm::vec4 v = sampleChannel(channel, time);
    if (channel.path == AnimationPath::translation) trs.t = glm::vec3(v);
    if (channel.path == AnimationPath::rotation) trs.r = v;
    if (channel.path == AnimationPath::scale) trs.s = glm::vec3(v);
  }
  for (const auto& [node, trs] : posed) locals[static_cast<size_t>(node)] = composeTrs(trs.t, trs.r, trs.s);
  return locals;
}

}  // namespace

glm::vec4 sampleChannel(const AnimationChannel& channel, float time) {
  const std::vector<float>& times = channel.times;
  bool cubic = channel.interpolation == Interpolation::cubicSpline;
  auto value = [&](size_t key) { return channel.values[cubic ? 3 * key + 1 : key]; };
  bool rotation = channel.path == AnimationPath::rotation;
  auto finish = [&](glm::vec4 v) { return rotation ? glm::normalize(v) : v; };
  if (!(time > times.front())) return finish(value(0));  // also a NaN time
  if (time >= times.back()) return finish(value(times.size() - 1));
  size_t next = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin());
  size_t key = next - 1;
  float delta = times[next] - times[key];
  float t = (time - times[key]) / delta;
  switch (channel.interpolation) {
    case Interpolation::step:
      return finish(value(key));
    case Interpolation::linear:
      return rotation ? slerp(value(key), value(next), t) : glm::mix(value(key), value(next), t);
    case Interpolation::cubicSpline: {
      // Hermite basis over the key interval, the tangents scaled by its length (glTF 2.0, Appendix C).
      glm::vec4 p0 = value(key), m0 = delta * channel.values[3 * key + 2];
      glm::vec4 p1 = value(next), m1 = delta * channel.values[3 * next];
      float t2 = t * t, t3 = t2 * t;
      return finish((2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1);
    }
  }
  return finish(value(key));
}

std::vector<glm::mat4> animatedWorlds(const Scene& scene, int animation, float time) {
  std::vector<glm::mat4> locals = animatedLocals(scene, animation, time);
  std::vector<glm::mat4> worlds(scene.nodes.size());
  for (size_t i = 0; i < scene.nodes.size(); ++i) worlds[i] = scene.nodes[i].world;
  for (int index : topDown(scene)) {
    int parent = scene.nodes[static_cast<size_t>(index)].parent;
    glm::mat4 parentWorld = parent >= 0 ? worlds[static_cast<size_t>(parent)] : glm::mat4(1.0f);
    worlds[static_cast<size_t>(index)] = parentWorld * locals[static_cast<size_t>(index)];
  }
  return worlds;
}

void poseScene(Scene& scene, int animation, float time) {
  std::vector<glm::mat4> locals = animatedLocals(scene, animation, time);
  std::vector<glm::mat4> worlds = animatedWorlds(scene, animation, time);
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    scene.nodes[i].local = locals[i];
    scene.nodes[i].world = worlds[i];
  }
}

}  // namespace lucent
