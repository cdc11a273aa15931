#include "scene/compose.h"

#include <fmt/format.h>

#include <vector>

namespace lucent {

void addScene(Scene& scene, const Scene& other, const glm::mat4& place) {
  const int images = static_cast<int>(scene.images.size()), samplers = static_cast<int>(scene.samplers.size());
  const int materials = static_cast<int>(scene.materials.size()), meshes = static_cast<int>(scene.meshes.size());
  const int cameras = static_cast<int>(scene.cameras.size()), lights = static_cast<int>(scene.lights.size());
  const int skins = static_cast<int>(scene.skins.size());
  const uint32_t vertices = static_cast<uint32_t>(scene.vertices.size());
  const uint32_t indices = static_cast<uint32_t>(scene.indices.size());
  const uint32_t deltas = static_cast<uint32_t>(scene.morphDeltas.size());

  // Per-vertex arrays that only one of the two scenes has get their neutral value for the other's vertices.
  auto appendPerVertex = [&](auto& into, const auto& from, const auto& neutral) {
    if (into.empty() && from.empty()) return;
    into.resize(vertices, neutral);
    if (from.empty())
      into.resize(vertices + other.vertices.size(), neutral);
    else
      into.insert(into.end(), from.begin(), from.end());
  };
  constexpr uint32_t kWhite = 0xffffffffu;
  appendPerVertex(scene.colors, other.colors, kWhite);
  appendPerVertex(scene.texcoords1, other.texcoords1, glm::vec2(0.0f));
  appendPerVertex(scene.skinning, other.skinning, SkinVertex{});
  if (!scene.restVertices.empty() || !other.restVertices.empty()) {
    if (scene.restVertices.empty()) scene.restVertices = scene.vertices;
    const std::vector<Vertex>& rest = other.restVertices.empty() ? other.vertices : other.restVertices;
    scene.restVertices.insert(scene.restVertices.end(), rest.begin(), rest.end());
  }
  scene.vertices.insert(scene.vertices.end(), other.vertices.begin(), other.vertices.end());
  scene.indices.insert(scene.indices.end(), other.indices.begin(), other.indices.end());
  scene.morphDeltas.insert(scene.morphDeltas.end(), other.morphDeltas.begin(), other.morphDeltas.end());

  scene.images.insert(scene.images.end(), other.images.begin(), other.images.end());
  scene.samplers.insert(scene.samplers.end(), other.samplers.begin(), other.samplers.end());
  for (Material m : other.materials) {
    for (TextureRef* t : {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion, &m.emissive}) {
      if (t->image >= 0) t->image += images;
      if (t->sampler >= 0) t->sampler += samplers;
    }
    scene.materials.push_back(std::move(m));
  }
  for (Mesh mesh : other.meshes) {
    for (Primitive& p : mesh.primitives) {
      p.firstVertex += vertices;
      p.firstIndex += indices;
      p.firstDelta += deltas;
      p.material += materials;
    }
    scene.meshes.push_back(std::move(mesh));
  }
  scene.cameras.insert(scene.cameras.end(), other.cameras.begin(), other.cameras.end());
  scene.lights.insert(scene.lights.end(), other.lights.begin(), other.lights.end());

  const int nodes = static_cast<int>(scene.nodes.size()) + 1;  // after the new root
  Node root;
  root.name = fmt::format("{} (placed)", other.name);
  root.local = root.world = place;
  for (int r : other.roots) root.children.push_back(r + nodes);
  scene.roots.push_back(static_cast<int>(scene.nodes.size()));
  scene.nodes.push_back(root);
  std::vector<bool> isRoot(other.nodes.size(), false);
  for (int r : other.roots) isRoot[static_cast<size_t>(r)] = true;
  for (size_t i = 0; i < other.nodes.size(); ++i) {
    Node node = other.nodes[i];
    node.parent = node.parent >= 0 ? node.parent + nodes : (isRoot[i] ? nodes - 1 : -1);
    for (int& child : node.children) child += nodes;
    if (node.mesh >= 0) node.mesh += meshes;
    if (node.camera >= 0) node.camera += cameras;
    if (node.light >= 0) node.light += lights;
    if (node.skin >= 0) node.skin += skins;
    node.world = place * node.world;
    scene.nodes.push_back(std::move(node));
  }
  for (int i : other.meshNodes) scene.meshNodes.push_back(i + nodes);
  for (int i : other.cameraNodes) scene.cameraNodes.push_back(i + nodes);
  for (int i : other.lightNodes) scene.lightNodes.push_back(i + nodes);
  for (int i : other.deformedNodes) scene.deformedNodes.push_back(i + nodes);
  for (Skin skin : other.skins) {
    for (int& joint : skin.joints) joint += nodes;
    scene.skins.push_back(std::move(skin));
  }
  for (Animation animation : other.animations) {
    for (AnimationChannel& channel : animation.channels) channel.node += nodes;
    scene.animations.push_back(std::move(animation));
  }
  scene.bounds.extend(transformBounds(other.bounds, place));
}

}  // namespace lucent
