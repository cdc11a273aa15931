// scene/compose.h: a scene placed into another keeps its geometry, materials, hierarchy, skins and animations, each
// index shifted past what the first scene already had.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "scene/animation.h"
#include "scene/compose.h"
#include "scene/gltf_loader.h"
#include "test_files.h"

namespace lucent {
namespace {

Scene load(const nlohmann::json& doc, const std::string& name) {
  auto dir = test::scratchDir("compose_" + name);
  test::write(dir / (name + ".gltf"), doc.dump());
  return loadGltf(dir / (name + ".gltf"));
}

TEST(Compose, APlacedSceneKeepsItsTrianglesMaterialsAndAnimation) {
  nlohmann::json first = test::TriangleFile().json();
  first["materials"] = {{{"name", "first"}}};
  first["meshes"][0]["primitives"][0]["material"] = 0;
  nlohmann::json second = test::TriangleFile().json();
  second["materials"] = {{{"name", "second"}}};
  second["meshes"][0]["primitives"][0]["material"] = 0;
  second["nodes"] = {{{"children", {1}}}, {{"mesh", 0}, {"translation", {0, 0, 1}}}};
  Scene a = load(first, "first"), b = load(second, "second");
  // An animation on the second file's child node, added in code: it must follow the node's new index.
  AnimationChannel lift{1, AnimationPath::translation, Interpolation::linear, {0.0f, 1.0f}, {}, {}, 0};
  lift.values = {glm::vec4(0, 0, 1, 0), glm::vec4(0, 3, 1, 0)};
  b.animations.push_back(Animation{"lift", {lift}, 0.0f, 1.0f});

  glm::mat4 place = glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(2));
  size_t materials = a.materials.size(), nodes = a.nodes.size();
  addScene(a, b, place);
  EXPECT_EQ(a.triangleCount(), 2u);
  ASSERT_EQ(a.meshNodes.size(), 2u);
  int placed = a.meshNodes[1];
  EXPECT_EQ(placed, static_cast<int>(nodes + 2));  // the new root, then the second file's two nodes
  const Node& node = a.nodes[static_cast<size_t>(placed)];
  const Primitive& primitive = a.meshes[static_cast<size_t>(node.mesh)].primitives[0];
  EXPECT_EQ(a.materials[static_cast<size_t>(primitive.material)].name, "second");
  EXPECT_EQ(static_cast<size_t>(primitive.material), materials);
  // Its corner (1, 0, 0): + (0, 0, 1) from the child, x2, + (10, 0, 0) from the placement.
  uint32_t corner = primitive.firstVertex + a.indices[primitive.firstIndex + 1];
  EXPECT_EQ(glm::vec3(node.world * glm::vec4(a.vertices[corner].position, 1.0f)), glm::vec3(12, 0, 2));
  EXPECT_EQ(a.bounds.max, glm::vec3(12, 2, 2));
  EXPECT_EQ(a.bounds.min, glm::vec3(0, 0, 0));
  // The animation moves the placed node, placed: at t = 1 the child stands 3 up, which the placement doubles.
  ASSERT_EQ(a.animations.size(), 1u);
  glm::mat4 lifted = animatedWorlds(a, 0, 1.0f)[static_cast<size_t>(placed)];
  EXPECT_EQ(glm::vec3(lifted * glm::vec4(0, 0, 0, 1)), glm::vec3(10, 6, 2));
}

}  // namespace
}  // namespace lucent
