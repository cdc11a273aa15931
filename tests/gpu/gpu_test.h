// Fixture for tests that need OpenGL: one headless 4.5 core context per process (ctest runs each test in its own
// process), a synchronous KHR_debug callback, and a check after every test that no GL error was reported.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <vector>

#include "gl/debug.h"
#include "platform/gl_context.h"
#include "scene/image_io.h"
#include "scene/scene.h"

namespace lucent::test {

class GpuTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite();
  static void TearDownTestSuite();
  void SetUp() override;
  void TearDown() override;
  // For tests that provoke an error on purpose (a shader that must not compile): errors so far are expected.
  void acceptGlErrorsSoFar() { errorsBefore_ = glErrorCount(); }

 private:
  uint64_t errorsBefore_ = 0;
};

std::filesystem::path outputDir(const std::string& name);

// Writes dir/animated.gltf (and slide.bin): the built-in Cornell box with one animation, "slide", that moves its
// short block 20 cm along -x over two seconds.
void writeAnimatedCornellBox(const std::filesystem::path& dir);

// Small scenes built in code, with analytic answers.
struct SceneBuilder {
  Scene scene;
  int addMaterial(const Material& material);
  // A quad centred at `center` spanning center +- u +- v, facing cross(u, v) (counter-clockwise).
  void addQuad(glm::vec3 center, glm::vec3 u, glm::vec3 v, int material);
  void addTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, int material);  // a node of its own
  // One node holding all `triangles` (one draw), each with its face normal; `texcoords`, when given, holds each
  // triangle's three texture coordinates (else they are zero).
  void addTriangles(const std::vector<std::array<glm::vec3, 3>>& triangles, int material,
                    const std::vector<std::array<glm::vec2, 3>>& texcoords = {});
  // An axis-aligned box from `lo` to `hi`; faces point inward (a room) or outward (a solid).
  void addBox(glm::vec3 lo, glm::vec3 hi, bool inward, int material);
  void addLight(const Light& light, glm::vec3 position, glm::vec3 direction);
  void addCamera(const Camera& camera, glm::vec3 position, glm::vec3 target, glm::vec3 up = {0, 1, 0});
  Scene build();  // computes bounds and node lists
};

}  // namespace lucent::test
