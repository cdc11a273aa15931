#include "scene/image_io.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "core/file.h"
#include "glsl/shared/environment.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"
#include "test_files.h"

namespace lucent {
namespace {

std::filesystem::path outputDir() {
  std::filesystem::path dir = std::filesystem::path(LUCENT_TEST_OUTPUT_DIR) / "image_io";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ImageIo, PngRoundTripIsExact) {
  ImageRGBA8 image{7, 3, {}};
  for (int i = 0; i < 7 * 3 * 4; ++i) image.pixels.push_back(static_cast<uint8_t>(i * 37 % 256));
  auto path = outputDir() / "roundtrip.png";
  writePng(path, image);
  ImageRGBA8 back = readPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
  // And through the in-memory decoder the glTF importer uses.
  std::string bytes = readFile(path);
  Image decoded = decodeImage(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "roundtrip.png");
  EXPECT_EQ(decoded.rgba, image.pixels);
}

TEST(ImageIo, ExrRoundTripWithinHalfPrecision) {
  ImageRGBA32F image{4, 2, {}};
  for (int i = 0; i < 4 * 2 * 4; ++i) image.pixels.push_back(0.001f * static_cast<float>(i * i * i) + 0.25f);
  auto path = outputDir() / "roundtrip.exr";
  writeExr(path, image);
  ImageRGBA32F back = readExr(path);
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  // EXR stores half floats: 11 significant bits, relative error at most 2^-11.
  for (size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_NEAR(back.pixels[i], image.pixels[i], image.pixels[i] * (1.0f / 2048.0f)) << i;
}

TEST(ImageIo, GarbageIsAnErrorNamingTheImage) {
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  try {
    decodeImage(garbage, sizeof(garbage), "scene.gltf: image 3");
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("scene.gltf: image 3: not a PNG or JPEG"), std::string::npos);
  }
  const uint8_t truncatedPng[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0};
  EXPECT_THROW(decodeImage(truncatedPng, sizeof(truncatedPng), "t.png"), Error);
}

// An environment map read from an EXR: its texels' RGB, and the equirectangular mapping (shared/environment.h)
// with bilinear filtering between texel centres, around in longitude and clamped at the poles.
TEST(Environment, ReadsTheMapAndLooksUpDirectionsAsTheShadersDo) {
  ImageRGBA32F image{8, 4, {}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 8; ++x) image.pixels.insert(image.pixels.end(), {float(x), float(y), 0.5f, 1.0f});
  std::filesystem::path path = outputDir() / "environment.exr";
  writeExr(path, image);  // half floats: every value here is exact
  Environment e = loadEnvironment(path);
  ASSERT_EQ(e.width, 8);
  ASSERT_EQ(e.height, 4);
  EXPECT_EQ(e.rgb[(2 * 8 + 5) * 3 + 0], 5.0f);
  EXPECT_EQ(e.rgb[(2 * 8 + 5) * 3 + 1], 2.0f);
  // Straight up and down: the first and last rows (clamped); along -Z: the middle column, u = 0.5.
  EXPECT_NEAR(gpu::environmentUv(glm::vec3(0, 0, -1)).x, 0.5f, 1e-6f);
  EXPECT_NEAR(gpu::environmentUv(glm::vec3(1, 0, 0)).x, 0.75f, 1e-6f);
  EXPECT_NEAR(gpu::environmentUv(glm::vec3(0, 1, 0)).y, 0.0f, 1e-6f);
  EXPECT_NEAR(environmentRadiance(e, glm::vec3(0, 1, 0)).y, 0.0f, 1e-5f);
  EXPECT_NEAR(environmentRadiance(e, glm::vec3(0, -1, 0)).y, 3.0f, 1e-5f);
  // On the horizon along -Z: between rows 1 and 2 and between columns 3 and 4 (u = 0.5 is the edge between them).
  glm::vec3 horizon = environmentRadiance(e, glm::vec3(0, 0, -1));
  EXPECT_NEAR(horizon.x, 3.5f, 1e-5f);
  EXPECT_NEAR(horizon.y, 1.5f, 1e-5f);
  // Along +Z, u = 0 (and 1): the seam, halfway between the last column and the first.
  EXPECT_NEAR(environmentRadiance(e, glm::vec3(0, 0, 1)).x, 3.5f, 1e-5f);  // (7 + 0) / 2
}

TEST(Environment, AMapThatIsNotRadianceIsRefusedNamingTheFileAndTexel) {
  ImageRGBA32F image{4, 2, std::vector<float>(4 * 2 * 4, 1.0f)};
  image.pixels[(1 * 4 + 2) * 4 + 1] = -0.5f;
  std::filesystem::path path = outputDir() / "negative_environment.exr";
  writeExr(path, image);
  try {
    loadEnvironment(path);
    ADD_FAILURE() << "a negative texel was read";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find(path.string() + ": texel (2, 1) holds -0.5 in channel G"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(loadEnvironment(outputDir() / "no_such_environment.exr"), Error);
}

// With an environment the loader adds no default sun; a scene loaded with one (by a caller that sets the map
// later) loses it to the map.
TEST(Environment, TakesThePlaceOfTheDefaultSun) {
  std::string file = test::TriangleFile{}.json().dump();  // one triangle, no light
  Scene sunlit = loadGltfFromMemory(file, "triangle.gltf", "");
  ASSERT_EQ(sunlit.lights.size(), 1u);
  EXPECT_EQ(sunlit.lights[0].name, kDefaultSunName);
  Environment e;
  e.name = "sky";
  e.width = 2;
  e.height = 1;
  e.rgb.assign(6, 1.0f);
  setEnvironment(sunlit, e);
  EXPECT_TRUE(sunlit.lights.empty());
  EXPECT_TRUE(sunlit.lightNodes.empty());
  EXPECT_EQ(std::count(sunlit.roots.begin(), sunlit.roots.end(), static_cast<int>(sunlit.nodes.size())), 0);
  EXPECT_TRUE(sunlit.environment.present());
  GltfOptions unlit;
  unlit.defaultSun = false;
  EXPECT_TRUE(loadGltfFromMemory(file, "triangle.gltf", "", unlit).lights.empty());
  Scene box = loadDefaultScene();  // brings its own light: kept
  size_t lights = box.lights.size();
  setEnvironment(box, e);
  EXPECT_EQ(box.lights.size(), lights);
}

// --sky (setSkyOfSun): the clear sky of the scene's own sun is skyEnvironment of its first directional light (towards
// it: the light node's +Z axis; its intensity as the illuminance), to the last bits of the direction; a scene without a
// directional light, or whose sun has set, is refused with a line naming it.
TEST(Environment, TheSkyOfTheScenesOwnSunFollowsItsDirectionAndIlluminance) {
  Scene scene;
  scene.source = "outdoor.gltf";
  Light spot;
  spot.type = LightType::spot;
  Light sun;
  sun.type = LightType::directional;
  sun.name = "sun";
  sun.intensity = 7.0f;
  scene.lights = {spot, sun};
  glm::vec3 towards = glm::normalize(glm::vec3(0.3f, 0.8f, -0.5f));
  glm::vec3 x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), towards)), y = glm::cross(towards, x);
  Node spotNode, sunNode;
  spotNode.light = 0;
  sunNode.light = 1;
  sunNode.world = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(towards, 0), glm::vec4(0, 0, 0, 1));
  scene.nodes = {spotNode, sunNode};
  scene.lightNodes = {0, 1};
  setSkyOfSun(scene);
  Environment expected = skyEnvironment(towards, 7.0f);
  ASSERT_EQ(scene.environment.rgb.size(), expected.rgb.size());
  float largest = 0.0f;  // the direction is normalized again from the node's axis: its last bits may differ
  for (size_t i = 0; i < expected.rgb.size(); ++i)
    largest = std::max(largest, std::abs(scene.environment.rgb[i] - expected.rgb[i]) / expected.rgb[i]);
  EXPECT_LT(largest, 1e-4f);
  EXPECT_NE(scene.environment.name.find("sun"), std::string::npos);

  scene.nodes[1].world[2] = glm::vec4(towards.x, -towards.y, towards.z, 0);  // below the horizon
  try {
    setSkyOfSun(scene);
    ADD_FAILURE() << "a sky for a sun below the horizon";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outdoor.gltf: its sun 'sun' is below the horizon"), std::string::npos)
        << e.what();
  }
  scene.lightNodes = {0};
  try {
    setSkyOfSun(scene);
    ADD_FAILURE() << "a sky without a sun";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("outdoor.gltf: the scene has no directional light"), std::string::npos)
        << e.what();
  }
}

// The default sky (Preetham et al.'s model): on a horizontal surface it gives a fifth of the sun's illuminance
// (integrated here over the map's texels with the same solid angles, independently of the generator's loop), a clear
// sky is bluer at the zenith than near the horizon away from the sun and brightest round the sun, and the ground
// below the horizon is one grey of radiance 0.2 (E_sun + E_sky) / pi.
TEST(Environment, TheDefaultSkyHasItsStatedIlluminanceColourAndGround) {
  const float elevation = 0.8726646f;  // 50 degrees
  glm::vec3 towardsSun(0.0f, std::sin(elevation), -std::cos(elevation));
  Environment sky = skyEnvironment(towardsSun, 3.0f);
  ASSERT_EQ(sky.width, 256);
  ASSERT_EQ(sky.height, 128);
  double horizontal = 0.0;
  auto at = [&](int row, int column) {
    const float* p = &sky.rgb[(static_cast<size_t>(row) * sky.width + column) * 3];
    return glm::dvec3(p[0], p[1], p[2]);
  };
  for (int row = 0; row < sky.height / 2; ++row) {
    double polar = (row + 0.5) / sky.height * 3.14159265358979;
    for (int column = 0; column < sky.width; ++column) {
      glm::dvec3 c = at(row, column);
      horizontal += (0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z) * std::cos(polar) * std::sin(polar) *
                    (2.0 * 3.14159265358979 / sky.width) * (3.14159265358979 / sky.height);
    }
  }
  double sunHorizontal = 3.0 * std::sin(elevation);
  EXPECT_NEAR(horizontal, 0.2 * sunHorizontal, 1e-4 * sunHorizontal);
  glm::dvec3 zenith = at(0, 0), awayHorizon = at(sky.height / 2 - 2, 0);  // column 0: azimuth +Z, away from the sun
  EXPECT_GT(zenith.z / zenith.x, awayHorizon.z / awayHorizon.x);
  EXPECT_GT(zenith.z, zenith.x);
  // Round the sun (middle column: azimuth -Z; the sun's row) against the opposite side at the same elevation.
  int sunRow = static_cast<int>((1.5707963 - elevation) / 3.14159265358979 * sky.height);
  EXPECT_GT(at(sunRow, sky.width / 2).y, 2.0 * at(sunRow, 0).y);
  double ground = 0.2 * 1.2 * sunHorizontal / 3.14159265358979;
  for (int row : {sky.height / 2, sky.height - 1})
    for (int column : {0, sky.width / 3}) EXPECT_NEAR(at(row, column).y, ground, 1e-6) << row << ", " << column;
  // A file without light gets the sun and this sky; one that brings its own light neither.
  Scene unlit = loadGltfFromMemory(test::TriangleFile{}.json().dump(), "triangle.gltf", "");
  EXPECT_TRUE(unlit.environment.present());
  EXPECT_FALSE(loadDefaultScene().environment.present());
}

}  // namespace
}  // namespace lucent
