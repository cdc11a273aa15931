#include "scene/animation.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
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
    if (channel.path == AnimationPath::weights) continue;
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

// Morph weights: each weight interpolated as a scalar (step, linear, or Hermite with its own tangents).
std::vector<float> sampleWeights(const AnimationChannel& channel, float time) {
  const std::vector<float>& times = channel.times;
  size_t n = channel.weightCount;
  bool cubic = channel.interpolation == Interpolation::cubicSpline;
  auto at = [&](size_t key, size_t part) {  // part: 0 in-tangent, 1 value, 2 out-tangent (cubic spline)
    return channel.weights.begin() + static_cast<std::ptrdiff_t>(((cubic ? 3 * key + part : key)) * n);
  };
  std::vector<float> out(n);
  auto copy = [&](size_t key) { std::copy(at(key, 1), at(key, 1) + static_cast<std::ptrdiff_t>(n), out.begin()); };
  if (!(time > times.front())) return copy(0), out;
  if (time >= times.back()) return copy(times.size() - 1), out;
  size_t next = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin());
  size_t key = next - 1;
  float delta = times[next] - times[key];
  float t = (time - times[key]) / delta, t2 = t * t, t3 = t2 * t;
  for (size_t i = 0; i < n; ++i) {
    float p0 = at(key, 1)[static_cast<std::ptrdiff_t>(i)], p1 = at(next, 1)[static_cast<std::ptrdiff_t>(i)];
    switch (channel.interpolation) {
      case Interpolation::step:
        out[i] = p0;
        break;
      case Interpolation::linear:
        out[i] = p0 + (p1 - p0) * t;
        break;
      case Interpolation::cubicSpline: {
        float m0 = delta * at(key, 2)[static_cast<std::ptrdiff_t>(i)],
              m1 = delta * at(next, 0)[static_cast<std::ptrdiff_t>(i)];
        out[i] = (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
        break;
      }
    }
  }
  return out;
}

std::vector<std::vector<float>> animatedWeights(const Scene& scene, int animation, float time) {
  std::vector<std::vector<float>> weights(scene.nodes.size());
  if (animation < 0 || static_cast<size_t>(animation) >= scene.animations.size()) return weights;
  for (const AnimationChannel& channel : scene.animations[static_cast<size_t>(animation)].channels)
    if (channel.path == AnimationPath::weights)
      weights[static_cast<size_t>(channel.node)] = sampleWeights(channel, time);
  return weights;
}

std::vector<Vertex> deformedVertices(const Scene& scene, int nodeIndex, const std::vector<glm::mat4>& worlds,
                                     const std::vector<std::vector<float>>& weights) {
  const Node& node = scene.nodes[static_cast<size_t>(nodeIndex)];
  const Mesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
  const std::vector<float>* w = &mesh.weights;
  if (!node.weights.empty()) w = &node.weights;
  if (static_cast<size_t>(nodeIndex) < weights.size() && !weights[static_cast<size_t>(nodeIndex)].empty())
    w = &weights[static_cast<size_t>(nodeIndex)];
  // The joint matrices in the node's space: inverse(node world) * joint world * inverse bind.
  std::vector<glm::mat4> joints;
  if (node.skin >= 0) {
    const Skin& skin = scene.skins[static_cast<size_t>(node.skin)];
    glm::mat4 world = worlds[static_cast<size_t>(nodeIndex)];
    glm::mat4 toNode = std::abs(glm::determinant(world)) > 1e-30f ? glm::inverse(world) : glm::mat4(1.0f);
    for (size_t j = 0; j < skin.joints.size(); ++j)
      joints.push_back(toNode * worlds[static_cast<size_t>(skin.joints[j])] * skin.inverseBind[j]);
  }
  std::vector<Vertex> out;
  for (const Primitive& primitive : mesh.primitives) {
    for (uint32_t i = 0; i < primitive.vertexCount; ++i) {
      size_t index = primitive.firstVertex + i;
      Vertex v = scene.restVertices[index];
      for (uint32_t t = 0; t < primitive.targetCount && t < w->size(); ++t) {
        float weight = (*w)[t];
        if (weight == 0.0f) continue;
        const MorphDelta& d =
            scene.morphDeltas[primitive.firstDelta + static_cast<size_t>(t) * primitive.vertexCount + i];
        v.position += weight * d.position;
        v.normal += weight * d.normal;
      }
      if (!joints.empty()) {
        const SkinVertex& s = scene.skinning[index];
        glm::mat4 m(0.0f);
        for (int k = 0; k < 4; ++k)
          if (s.weights[k] != 0.0f) m += s.weights[k] * joints[s.joints[k]];
        if (s.weights != glm::vec4(0.0f)) {
          v.position = glm::vec3(m * glm::vec4(v.position, 1.0f));
          glm::mat3 linear(m);
          glm::mat3 normalMatrix = std::abs(glm::determinant(linear)) > 1e-30f ? glm::inverseTranspose(linear) : linear;
          v.normal = normalMatrix * v.normal;
          v.tangent = glm::vec4(linear * glm::vec3(v.tangent), v.tangent.w);
        }
      }
      float length = glm::length(v.normal);
      v.normal = length > 0.0f ? v.normal / length : scene.restVertices[index].normal;
      float tangentLength = glm::length(glm::vec3(v.tangent));
      if (tangentLength > 0.0f) v.tangent = glm::vec4(glm::vec3(v.tangent) / tangentLength, v.tangent.w);
      out.push_back(v);
    }
  }
  return out;
}

void deformMeshes(Scene& scene, const std::vector<glm::mat4>& worlds, const std::vector<std::vector<float>>& weights) {
  for (int nodeIndex : scene.deformedNodes) {
    std::vector<Vertex> posed = deformedVertices(scene, nodeIndex, worlds, weights);
    size_t k = 0;
    for (Primitive& primitive :
         scene.meshes[static_cast<size_t>(scene.nodes[static_cast<size_t>(nodeIndex)].mesh)].primitives) {
      primitive.bounds = Bounds{};
      for (uint32_t i = 0; i < primitive.vertexCount; ++i, ++k) {
        scene.vertices[primitive.firstVertex + i] = posed[k];
        primitive.bounds.extend(posed[k].position);
      }
    }
  }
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
  std::vector<std::vector<float>> weights = animatedWeights(scene, animation, time);
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    scene.nodes[i].local = locals[i];
    scene.nodes[i].world = worlds[i];
    if (!weights[i].empty()) scene.nodes[i].weights = weights[i];
  }
  deformMeshes(scene, worlds, weights);
}

}  // namespace lucent
