// glTF animations (glTF 2.0, 3.11 and Appendix C): the loader's channels and the sampler's values against answers
// worked out by hand, the poses' world transforms, and the files the specification forbids.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/animation.h"
#include "scene/gltf_loader.h"
#include "test_files.h"

namespace lucent {
namespace {

// Adds a channel animating node `node`'s `path` to animation 0 of `doc`, its key times and values (3 or 4 floats
// each) in a buffer of their own.
void addChannel(nlohmann::json& doc, int node, const std::string& path, const std::string& interpolation,
                const std::vector<float>& times, const std::vector<float>& values) {
  std::string bytes;
  for (float v : times) bytes.append(reinterpret_cast<const char*>(&v), 4);
  for (float v : values) bytes.append(reinterpret_cast<const char*>(&v), 4);
  doc["buffers"].push_back(
      {{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
  size_t buffer = doc["buffers"].size() - 1, views = doc["bufferViews"].size(), accessors = doc["accessors"].size();
  doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", times.size() * 4}});
  doc["bufferViews"].push_back(
      {{"buffer", buffer}, {"byteOffset", times.size() * 4}, {"byteLength", values.size() * 4}});
  int width = path == "rotation" ? 4 : 3;
  doc["accessors"].push_back({{"bufferView", views},
                              {"componentType", 5126},
                              {"count", times.size()},
                              {"type", "SCALAR"},
                              {"min", {times.front()}},
                              {"max", {times.back()}}});
  doc["accessors"].push_back({{"bufferView", views + 1},
                              {"componentType", 5126},
                              {"count", values.size() / static_cast<size_t>(width)},
                              {"type", width == 4 ? "VEC4" : "VEC3"}});
  if (!doc.contains("animations"))
    doc["animations"] = {{{"channels", nlohmann::json::array()}, {"samplers", nlohmann::json::array()}}};
  nlohmann::json& animation = doc["animations"][0];
  animation["samplers"].push_back({{"input", accessors}, {"output", accessors + 1}, {"interpolation", interpolation}});
  animation["channels"].push_back(
      {{"sampler", animation["samplers"].size() - 1}, {"target", {{"node", node}, {"path", path}}}});
}

Scene load(const nlohmann::json& doc, const std::string& name) {
  auto dir = test::scratchDir("animation_" + name);
  test::write(dir / (name + ".gltf"), doc.dump());
  return loadGltf(dir / (name + ".gltf"));
}

std::string loadError(const nlohmann::json& doc, const std::string& name) {
  try {
    load(doc, name);
  } catch (const Error& e) {
    return e.what();
  }
  return "loaded";
}

void expectNear(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[i], b[i], tolerance) << i;
}

// Linear translation and step scale on the triangle's node: values between keys, the first value before the first
// key, the last after the last; the world transform is T * R * S of them; the bounds hold every key's pose.
TEST(Animation, LinearAndStepChannelsPoseTheNodeAndHoldTheirEnds) {
  nlohmann::json doc = test::TriangleFile().json();
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 2.0f}, {0, 0, 0, 4, 2, 0});
  addChannel(doc, 0, "scale", "STEP", {0.0f, 1.0f}, {1, 1, 1, 2, 2, 2});
  Scene scene = load(doc, "linear");
  ASSERT_EQ(scene.animations.size(), 1u);
  const Animation& a = scene.animations[0];
  EXPECT_EQ(a.start, 0.0f);
  EXPECT_EQ(a.end, 2.0f);
  EXPECT_TRUE(scene.nodes[0].dynamic);
  expectNear(glm::vec3(sampleChannel(a.channels[0], 0.5f)), {1.0f, 0.5f, 0.0f});
  expectNear(glm::vec3(sampleChannel(a.channels[0], -1.0f)), {0.0f, 0.0f, 0.0f});
  expectNear(glm::vec3(sampleChannel(a.channels[0], 3.0f)), {4.0f, 2.0f, 0.0f});
  expectNear(glm::vec3(sampleChannel(a.channels[1], 0.999f)), {1.0f, 1.0f, 1.0f});
  expectNear(glm::vec3(sampleChannel(a.channels[1], 1.0f)), {2.0f, 2.0f, 2.0f});
  // At t = 1.5: translation (3, 1.5, 0), scale 2: the triangle's corner (1, 0, 0) lands at (5, 1.5, 0).
  glm::mat4 world = animatedWorlds(scene, 0, 1.5f)[0];
  expectNear(glm::vec3(world * glm::vec4(1, 0, 0, 1)), {5.0f, 1.5f, 0.0f});
  // The last key's pose (translation (4, 2, 0), scale 2) reaches (6, 4, 0); the rest pose starts at the origin.
  expectNear(scene.bounds.min, {0.0f, 0.0f, 0.0f});
  expectNear(scene.bounds.max, {6.0f, 4.0f, 0.0f});
  Scene posed = scene;
  poseScene(posed, 0, 1.5f);
  EXPECT_EQ(posed.nodes[0].world, world);
}

// Rotations interpolate spherically along the shorter arc: from the identity to -q, q a quarter turn about y (the
// same rotation), halfway is an eighth turn about y, not the long way round.
TEST(Animation, RotationsSlerpAlongTheShorterArc) {
  nlohmann::json doc = test::TriangleFile().json();
  float s = std::sin(glm::radians(45.0f)), c = std::cos(glm::radians(45.0f));
  addChannel(doc, 0, "rotation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 1, 0, -s, 0, -c});
  Scene scene = load(doc, "rotation");
  glm::vec4 half = sampleChannel(scene.animations[0].channels[0], 0.5f);
  glm::quat expected = glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 1, 0));
  EXPECT_NEAR(std::abs(glm::dot(half, glm::vec4(expected.x, expected.y, expected.z, expected.w))), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(half), 1.0f, 1e-6f);
  // A third of the way: 30 degrees; the corner (1, 0, 0) turns to (cos 30, 0, -sin 30).
  glm::mat4 world = animatedWorlds(scene, 0, 1.0f / 3.0f)[0];
  expectNear(glm::vec3(world * glm::vec4(1, 0, 0, 1)),
             {std::cos(glm::radians(30.0f)), 0.0f, -std::sin(glm::radians(30.0f))});
}

// A cubic Hermite spline reproduces any cubic whose values and derivatives it is given at the keys: x(t) = t^2 on
// keys at t = 1 and 3 (values 1 and 9, slopes 2 and 6, per second: the sampler scales them by the interval) reads
// t^2 in between; y(t) = t^3 - t (values 0, 24; slopes 2, 26) reads t^3 - t.
TEST(Animation, CubicSplinesReproduceTheCubicTheirKeysDescribe) {
  nlohmann::json doc = test::TriangleFile().json();
  // Per key: in-tangent, value, out-tangent (x, y, z each).
  addChannel(doc, 0, "translation", "CUBICSPLINE", {1.0f, 3.0f},
             {2, 2, 0, 1, 0, 0, 2, 2, 0,  //
              6, 26, 0, 9, 24, 0, 6, 26, 0});
  Scene scene = load(doc, "cubic");
  const AnimationChannel& channel = scene.animations[0].channels[0];
  for (float t : {1.0f, 1.5f, 2.0f, 2.25f, 2.9f, 3.0f}) {
    SCOPED_TRACE(t);
    expectNear(glm::vec3(sampleChannel(channel, t)), {t * t, t * t * t - t, 0.0f}, 1e-4f);
  }
}

// A child of an animated node moves with it and is dynamic (re-voxelized when it moves).
TEST(Animation, ChildrenMoveWithTheirAnimatedParent) {
  nlohmann::json doc = test::TriangleFile().json();
  doc["nodes"] = {{{"children", {1}}, {"translation", {0, 0, -1}}}, {{"mesh", 0}, {"translation", {1, 0, 0}}}};
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 0, 10, 0});
  Scene scene = load(doc, "child");
  EXPECT_TRUE(scene.nodes[1].dynamic);
  glm::mat4 world = animatedWorlds(scene, 0, 0.5f)[1];
  expectNear(glm::vec3(world * glm::vec4(0, 0, 0, 1)), {1.0f, 5.0f, 0.0f});  // the parent's (0, 5, 0), the child's +x
  // Before any pose the nodes stand as the file places them (the parent's rest translation is (0, 0, -1)).
  expectNear(glm::vec3(scene.nodes[1].world * glm::vec4(0, 0, 0, 1)), {1.0f, 0.0f, -1.0f});
}

// An accessor over `bytes` in a buffer of its own; returns its index.
size_t addAccessor(nlohmann::json& doc, const std::string& bytes, int componentType, size_t count,
                   const std::string& type) {
  doc["buffers"].push_back(
      {{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bytes)}});
  doc["bufferViews"].push_back(
      {{"buffer", doc["buffers"].size() - 1}, {"byteOffset", 0}, {"byteLength", bytes.size()}});
  doc["accessors"].push_back({{"bufferView", doc["bufferViews"].size() - 1},
                              {"componentType", componentType},
                              {"count", count},
                              {"type", type}});
  return doc["accessors"].size() - 1;
}
template <class T>
std::string bytesOf(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// Linear blend skinning (glTF 2.0, 3.7.3): a triangle (0,0,0), (1,1,0), (0,2,0) on two joints, the root and a child
// one metre up whose inverse bind matrix undoes that; the first vertex follows the root, the last the child, the
// middle one both halves. The child turns a quarter about z: (0,2,0) goes to (-1,1,0), and (1,1,0) to the mean of
// (1,1,0) and (0,2,0). The skinned node's own translation is ignored, as glTF requires.
TEST(Animation, SkinsBlendTheirJointsAndIgnoreTheSkinnedNodesTransform) {
  test::TriangleFile triangle;
  triangle.positions = {0, 0, 0, 1, 1, 0, 0, 2, 0};
  nlohmann::json doc = triangle.json();
  doc["accessors"][0]["max"] = {1, 2, 0};
  size_t joints = addAccessor(doc, bytesOf(std::vector<uint8_t>{0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0}), 5121, 3, "VEC4");
  size_t weights =
      addAccessor(doc, bytesOf(std::vector<float>{1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 0, 1, 0, 0}), 5126, 3, "VEC4");
  glm::mat4 inverseBind = glm::translate(glm::mat4(1.0f), glm::vec3(0, -1, 0));
  std::vector<float> matrices(32);
  for (int c = 0; c < 16; ++c) matrices[static_cast<size_t>(c)] = c % 5 == 0 ? 1.0f : 0.0f;
  for (int c = 0; c < 16; ++c) matrices[16 + static_cast<size_t>(c)] = inverseBind[c / 4][c % 4];
  size_t bind = addAccessor(doc, bytesOf(matrices), 5126, 2, "MAT4");
  doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
  doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = weights;
  doc["nodes"] = {
      {{"mesh", 0}, {"skin", 0}, {"translation", {5, 0, 0}}}, {{"children", {2}}}, {{"translation", {0, 1, 0}}}};
  doc["scenes"][0]["nodes"] = {0, 1};
  doc["skins"] = {{{"joints", {1, 2}}, {"inverseBindMatrices", bind}}};
  float s = std::sin(glm::radians(45.0f)), c = std::cos(glm::radians(45.0f));
  addChannel(doc, 2, "rotation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0, s, c});
  Scene scene = load(doc, "skin");
  ASSERT_EQ(scene.deformedNodes, std::vector<int>{0});
  EXPECT_TRUE(scene.nodes[0].dynamic);
  auto worldPositions = [&](const Scene& posed) {
    std::vector<glm::vec3> out;
    for (uint32_t i = 0; i < 3; ++i)
      out.push_back(glm::vec3(posed.nodes[0].world * glm::vec4(posed.vertices[i].position, 1.0f)));
    return out;
  };
  std::vector<glm::vec3> rest = worldPositions(scene);  // the rest pose: the joints as bound
  expectNear(rest[0], {0, 0, 0});
  expectNear(rest[1], {1, 1, 0});
  expectNear(rest[2], {0, 2, 0});
  Scene posed = scene;
  poseScene(posed, 0, 1.0f);
  std::vector<glm::vec3> turned = worldPositions(posed);
  expectNear(turned[0], {0, 0, 0});
  expectNear(turned[1], {0.5f, 1.5f, 0});
  expectNear(turned[2], {-1, 1, 0});
  // The normal (0, 0, 1) of a turn about z stays; the bounds hold the turned pose.
  expectNear(posed.vertices[2].normal, {0, 0, 1});
  EXPECT_LE(scene.bounds.min.x, -1.0f + 1e-5f);
}

// A vertex that names a joint its skin does not have, and JOINTS_0 without WEIGHTS_0, are refused.
TEST(Animation, SkinnedVerticesMustNameTheirSkinsJoints) {
  nlohmann::json doc = test::TriangleFile().json();
  size_t joints = addAccessor(doc, bytesOf(std::vector<uint8_t>{0, 0, 0, 0, 3, 0, 0, 0, 0, 0, 0, 0}), 5121, 3, "VEC4");
  size_t weights = addAccessor(doc, bytesOf(std::vector<float>{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}), 5126, 3, "VEC4");
  doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"] = joints;
  doc["nodes"] = {{{"mesh", 0}, {"skin", 0}}, nlohmann::json::object()};
  doc["scenes"][0]["nodes"] = {0, 1};
  doc["skins"] = {{{"joints", {1}}}};
  EXPECT_NE(loadError(doc, "unweighted").find("has JOINTS_0 without WEIGHTS_0"), std::string::npos)
      << loadError(doc, "unweighted");
  doc["meshes"][0]["primitives"][0]["attributes"]["WEIGHTS_0"] = weights;
  EXPECT_NE(loadError(doc, "joint").find("vertex 1 of its mesh uses joint 3, but skin 'skin0' has 1"),
            std::string::npos)
      << loadError(doc, "joint");
}

// Morph targets (glTF 2.0, 3.7.2.2) with animated weights: from (1, 0) at t = 0 to (0, 1) at t = 1, so halfway the
// triangle lies at the mean of the two targets' positions; the mesh's default weights pose it at rest.
TEST(Animation, AMorphHalfwayBetweenTwoTargetsIsTheirMean) {
  nlohmann::json doc = test::TriangleFile().json();
  std::vector<float> up = {0, 0, 1, 0, 0, 1, 0, 0, 1}, side = {2, 0, 0, 0, 0, 0, 0, 4, 0};
  size_t a = addAccessor(doc, bytesOf(up), 5126, 3, "VEC3"), b = addAccessor(doc, bytesOf(side), 5126, 3, "VEC3");
  doc["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", a}}, {{"POSITION", b}}};
  doc["meshes"][0]["weights"] = {0.25, 0.0};
  std::vector<float> keys = {1, 0, 0, 1};
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 0, 0, 0});  // a channel to replace
  size_t output = addAccessor(doc, bytesOf(keys), 5126, 4, "SCALAR");
  doc["animations"][0]["samplers"][0]["output"] = output;
  doc["animations"][0]["channels"][0]["target"]["path"] = "weights";
  Scene scene = load(doc, "morph");
  ASSERT_EQ(scene.deformedNodes, std::vector<int>{0});
  expectNear(scene.vertices[1].position, {1, 0, 0.25f});  // rest: the default weights (0.25, 0)
  poseScene(scene, 0, 0.5f);
  const glm::vec3 base[3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  for (size_t i = 0; i < 3; ++i) {
    glm::vec3 first = base[i] + glm::vec3(up[3 * i], up[3 * i + 1], up[3 * i + 2]);
    glm::vec3 second = base[i] + glm::vec3(side[3 * i], side[3 * i + 1], side[3 * i + 2]);
    expectNear(scene.vertices[i].position, 0.5f * (first + second));
  }
}

// What glTF 2.0 forbids is refused with a message naming the channel: key times that do not increase, a value count
// that does not match the keys, a node given by a matrix, a path that is not a node property, weights of a node
// without morph targets.
TEST(Animation, FilesTheSpecificationForbidsAreRefused) {
  nlohmann::json base = test::TriangleFile().json();
  nlohmann::json doc = base;
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f, 1.0f}, {0, 0, 0, 1, 0, 0, 2, 0, 0});
  EXPECT_NE(loadError(doc, "times").find("channel 0: key time 2 (1) is not finite and greater than the one before"),
            std::string::npos)
      << loadError(doc, "times");
  doc = base;
  addChannel(doc, 0, "translation", "CUBICSPLINE", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  EXPECT_NE(loadError(doc, "count").find("has 2 key times but 2 values (6 expected)"), std::string::npos)
      << loadError(doc, "count");
  doc = base;
  doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  EXPECT_NE(loadError(doc, "matrix").find("which has a matrix"), std::string::npos) << loadError(doc, "matrix");
  doc = base;
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  doc["animations"][0]["channels"][0]["target"]["path"] = "colour";
  EXPECT_NE(loadError(doc, "path").find("animates 'colour', which is not a node property"), std::string::npos)
      << loadError(doc, "path");
  doc = base;
  addChannel(doc, 0, "translation", "LINEAR", {0.0f, 1.0f}, {0, 0, 0, 1, 0, 0});
  doc["animations"][0]["channels"][0]["target"]["path"] = "weights";
  EXPECT_NE(loadError(doc, "weights").find("animates the weights of node 'node0', which has no morph targets"),
            std::string::npos)
      << loadError(doc, "weights");
}

}  // namespace
}  // namespace lucent
