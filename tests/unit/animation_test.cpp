// glTF animations (glTF 2.0, 3.11 and Appendix C): the loader's channels and the sampler's values against answers
// worked out by hand, the poses' world transforms, and the files the specification forbids.
#include <gtest/gtest.h>

#include <cmath>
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

// What glTF 2.0 forbids is refused with a message naming the channel: key times that do not increase, a value count
// that does not match the keys, a node given by a matrix, a path that is not a node property. A channel of morph
// target weights is skipped with a warning.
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
  testing::internal::CaptureStderr();
  Scene scene = load(doc, "weights");
  std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_TRUE(scene.animations.empty());
  EXPECT_NE(printed.find("1 animation channel(s) of morph target weights are not played"), std::string::npos)
      << printed;
}

}  // namespace
}  // namespace lucent
