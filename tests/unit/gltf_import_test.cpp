// Imports every asset shipped in assets/ and checks what Lucent built against the file's own JSON (read here
// with nlohmann::json, independently of tinygltf and the importer).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/error.h"
#include "core/file.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "test_files.h"

namespace lucent {
namespace {

std::vector<std::filesystem::path> shippedAssets() {
  std::vector<std::filesystem::path> out;
  for (const auto& entry :
       std::filesystem::recursive_directory_iterator(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets"))
    if (entry.path().extension() == ".gltf" || entry.path().extension() == ".glb") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Counts from the JSON: drawn primitives and triangles of the default scene's hierarchy, lights and cameras there.
struct JsonCounts {
  size_t meshes = 0, materials = 0, lights = 0, cameras = 0, nodes = 0;
  size_t lightNodes = 0, cameraNodes = 0, meshNodes = 0, triangles = 0;
};

JsonCounts countJson(const nlohmann::json& doc) {
  JsonCounts c;
  c.meshes = doc.value("meshes", nlohmann::json::array()).size();
  c.materials = doc.value("materials", nlohmann::json::array()).size();
  c.cameras = doc.value("cameras", nlohmann::json::array()).size();
  c.nodes = doc.value("nodes", nlohmann::json::array()).size();
  if (doc.contains("extensions") && doc["extensions"].contains("KHR_lights_punctual"))
    c.lights = doc["extensions"]["KHR_lights_punctual"]["lights"].size();
  std::function<void(int)> visit = [&](int index) {
    const auto& node = doc["nodes"][static_cast<size_t>(index)];
    if (node.contains("mesh")) {
      ++c.meshNodes;
      for (const auto& primitive : doc["meshes"][node["mesh"].get<size_t>()]["primitives"]) {
        size_t count = primitive.contains("indices")
                           ? doc["accessors"][primitive["indices"].get<size_t>()]["count"].get<size_t>()
                           : doc["accessors"][primitive["attributes"]["POSITION"].get<size_t>()]["count"].get<size_t>();
        c.triangles += count / 3;
      }
    }
    if (node.contains("camera")) ++c.cameraNodes;
    if (node.contains("extensions") && node["extensions"].contains("KHR_lights_punctual")) ++c.lightNodes;
    for (const auto& child : node.value("children", nlohmann::json::array())) visit(child.get<int>());
  };
  for (const auto& root : doc["scenes"][doc.value("scene", 0)]["nodes"]) visit(root.get<int>());
  return c;
}

TEST(GltfImport, EveryShippedAssetMatchesItsFile) {
  auto assets = shippedAssets();
  ASSERT_FALSE(assets.empty());
  for (const auto& path : assets) {
    SCOPED_TRACE(path.string());
    ASSERT_EQ(path.extension(), ".gltf") << "add .glb JSON-chunk parsing to this test";
    nlohmann::json doc = nlohmann::json::parse(readFile(path));
    JsonCounts expected = countJson(doc);
    Scene scene = loadGltf(path);
    EXPECT_EQ(scene.meshes.size(), expected.meshes);
    // Lucent appends the glTF default material only when some primitive has none.
    EXPECT_GE(scene.materials.size(), expected.materials);
    EXPECT_LE(scene.materials.size(), expected.materials + 1);
    EXPECT_EQ(scene.lights.size(), expected.lights);
    EXPECT_EQ(scene.cameras.size(), expected.cameras);
    EXPECT_EQ(scene.nodes.size(), expected.nodes);
    EXPECT_EQ(scene.lightNodes.size(), expected.lightNodes);
    EXPECT_EQ(scene.cameraNodes.size(), expected.cameraNodes);
    EXPECT_EQ(scene.meshNodes.size(), expected.meshNodes);
    EXPECT_EQ(scene.triangleCount(), expected.triangles);
    EXPECT_FALSE(scene.bounds.empty());
  }
}

TEST(GltfImport, DefaultSceneIsTheShippedCornellBox) {
  Scene builtIn = loadDefaultScene();
  Scene shipped = loadGltf(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets/cornell_box.gltf");
  EXPECT_EQ(builtIn.name, "cornell_box");
  EXPECT_EQ(builtIn.triangleCount(), shipped.triangleCount());
  EXPECT_EQ(builtIn.vertices.size(), shipped.vertices.size());
  ASSERT_EQ(builtIn.lights.size(), 1u);
  EXPECT_EQ(builtIn.lights[0].type, LightType::spot);
  // The ceiling panel emits through KHR_materials_emissive_strength.
  bool emitter = false;
  for (const Material& m : builtIn.materials) emitter |= m.emits() && m.emissiveStrength > 1.0f;
  EXPECT_TRUE(emitter);
}

TEST(GltfImport, CornellBoxHierarchyComposesTransforms) {
  Scene scene = loadDefaultScene();
  // The blocks sit under a parent node: their world transforms are parent * local, and their bounds lie in the room.
  for (int index : scene.meshNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(index)];
    glm::mat4 expected = node.local;
    for (int p = node.parent; p >= 0; p = scene.nodes[static_cast<size_t>(p)].parent)
      expected = scene.nodes[static_cast<size_t>(p)].local * expected;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(node.world[c][r], expected[c][r], 1e-6f);
  }
  EXPECT_NEAR(scene.bounds.min.y, 0.0f, 1e-5f);
  EXPECT_NEAR(scene.bounds.max.y, 1.0f, 1e-5f);
}

// The GI test scenes with known answers (assets/README.md): the facts each answer rests on are in the files.
Scene loadAsset(const std::string& file) {
  return loadGltf(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets" / file);
}

int findNode(const Scene& scene, const std::string& name) {
  for (size_t i = 0; i < scene.nodes.size(); ++i)
    if (scene.nodes[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no node named " << name;
  return 0;
}

glm::vec3 nodePosition(const Scene& scene, int node) {
  return glm::vec3(scene.nodes[static_cast<size_t>(node)].world[3]);
}

Bounds meshNodeBounds(const Scene& scene, const std::string& name) {
  const Node& node = scene.nodes[static_cast<size_t>(findNode(scene, name))];
  Bounds bounds;
  if (node.mesh >= 0)
    for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives)
      bounds.extend(transformBounds(p.bounds, node.world));
  return bounds;
}

// The material of the first primitive of the mesh node called `name`.
const Material& firstMaterial(const Scene& scene, const std::string& name) {
  const Node& node = scene.nodes[static_cast<size_t>(findNode(scene, name))];
  const Mesh& mesh = scene.meshes[static_cast<size_t>(std::max(node.mesh, 0))];
  return scene.materials[static_cast<size_t>(mesh.primitives.at(0).material)];
}

glm::vec3 emittedRadiance(const Material& m) { return m.emissiveFactor * m.emissiveStrength; }

bool inside(const glm::vec3& p, const Bounds& b) {
  return glm::all(glm::greaterThan(p, b.min)) && glm::all(glm::lessThan(p, b.max));
}

// Positions are written with 6 decimals and read as floats: 1e-5 m absorbs both roundings.
constexpr float kPositionTolerance = 1e-5f;

void expectBounds(const Bounds& b, glm::vec3 min, glm::vec3 max) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min[i], min[i], kPositionTolerance) << "axis " << i;
    EXPECT_NEAR(b.max[i], max[i], kPositionTolerance) << "axis " << i;
  }
}

TEST(GltfImport, GiTestScenesHoldWhatTheirKnownAnswersAssume) {
  struct Expected {
    std::string file;
    size_t meshes, nodes, lights, emissiveMaterials;
    glm::vec3 min, max;
    bool cameraInside;  // within the bounds (all but the open showcase, seen from in front)
  };
  const glm::vec3 leakMin(-3.2f, -0.4f, -1.6f), leakMax(3.2f, 2.8f, 1.6f);
  const std::vector<Expected> scenes = {
      {"furnace_box.gltf", 1, 2, 0, 1, {-1, 0, -1}, {1, 2, 1}, true},
      {"two_room_leak_0.25vox.gltf", 3, 5, 1, 1, leakMin, leakMax, true},
      {"two_room_leak_0.5vox.gltf", 3, 5, 1, 1, leakMin, leakMax, true},
      {"two_room_leak_1vox.gltf", 3, 5, 1, 1, leakMin, leakMax, true},
      {"two_room_leak_2vox.gltf", 3, 5, 1, 1, leakMin, leakMax, true},
      {"two_room_leak_4vox.gltf", 3, 5, 1, 1, leakMin, leakMax, true},
      {"open_plane_dome.gltf", 2, 3, 0, 1, {-10, 0, -10}, {10, 10, 10}, true},
      {"glossy_floor_cubes.gltf", 8, 10, 0, 4, {-3, 0, -3}, {3, 3, 3}, false},
      {"sunlit_courtyard.gltf", 5, 7, 1, 0, {-4.25f, -0.2f, -4.25f}, {4.25f, 3.25f, 4.25f}, true},
  };
  for (const Expected& e : scenes) {
    SCOPED_TRACE(e.file);
    Scene scene = loadAsset(e.file);
    EXPECT_EQ(scene.meshes.size(), e.meshes);
    EXPECT_EQ(scene.nodes.size(), e.nodes);
    EXPECT_EQ(scene.lights.size(), e.lights);
    EXPECT_EQ(scene.lightNodes.size(), e.lights);
    EXPECT_EQ(
        std::count_if(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.emits(); }),
        static_cast<std::ptrdiff_t>(e.emissiveMaterials));
    ASSERT_EQ(scene.cameraNodes.size(), 1u);
    EXPECT_TRUE(scene.cameras[0].perspective);
    expectBounds(scene.bounds, e.min, e.max);
    EXPECT_EQ(inside(nodePosition(scene, scene.cameraNodes[0]), scene.bounds), e.cameraInside);
  }

  // Furnace: one inward-facing material of albedo 0.5 (dielectric, roughness 1) emitting radiance 1.
  Scene furnace = loadAsset("furnace_box.gltf");
  ASSERT_EQ(furnace.materials.size(), 1u);
  EXPECT_EQ(furnace.materials[0].baseColorFactor, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_EQ(furnace.materials[0].metallic, 0.0f);
  EXPECT_EQ(furnace.materials[0].roughness, 1.0f);
  EXPECT_EQ(emittedRadiance(furnace.materials[0]), glm::vec3(1.0f));

  // Leak: the divider is T voxels of 0.1 m thick; the point light and the emitter are in room A, the camera in B.
  const std::vector<std::pair<std::string, float>> thicknesses = {
      {"0.25", 0.25f}, {"0.5", 0.5f}, {"1", 1.0f}, {"2", 2.0f}, {"4", 4.0f}};
  for (const auto& [label, voxels] : thicknesses) {
    SCOPED_TRACE(label);
    Scene leak = loadAsset("two_room_leak_" + label + "vox.gltf");
    Bounds divider = meshNodeBounds(leak, "divider");
    EXPECT_NEAR(divider.extent().x, 0.1f * voxels, kPositionTolerance);
    EXPECT_NEAR(divider.center().x, 0.05f, kPositionTolerance);
    EXPECT_NEAR(divider.min.y, 0.0f, kPositionTolerance);  // floor to ceiling, wall to wall: no gap around it
    EXPECT_NEAR(divider.max.y, 2.4f, kPositionTolerance);
    EXPECT_NEAR(divider.extent().z, 2.4f, kPositionTolerance);
    ASSERT_EQ(leak.lights.size(), 1u);
    EXPECT_EQ(leak.lights[0].type, LightType::point);
    EXPECT_LT(nodePosition(leak, leak.lightNodes[0]).x, divider.min.x);
    EXPECT_LT(meshNodeBounds(leak, "panel_room_a").max.x, divider.min.x);
    EXPECT_GT(nodePosition(leak, leak.cameraNodes[0]).x, divider.max.x);
  }

  // Dome: an albedo-0.5 ground under a black dome of radiance 1 whose rim meets the ground's.
  Scene dome = loadAsset("open_plane_dome.gltf");
  const Material& ground = firstMaterial(dome, "ground");
  const Material& sky = firstMaterial(dome, "dome");
  EXPECT_EQ(ground.baseColorFactor, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_FALSE(ground.emits());
  EXPECT_EQ(emittedRadiance(sky), glm::vec3(1.0f));
  EXPECT_EQ(glm::vec3(sky.baseColorFactor), glm::vec3(0.0f));
  expectBounds(meshNodeBounds(dome, "ground"), {-10, 0, -10}, {10, 0, 10});

  // Courtyard: a directional sun travelling down and towards +Z (from the covered half), through a roof over z < 0.
  Scene courtyard = loadAsset("sunlit_courtyard.gltf");
  ASSERT_EQ(courtyard.lights.size(), 1u);
  EXPECT_EQ(courtyard.lights[0].type, LightType::directional);
  glm::vec3 travel = glm::vec3(courtyard.nodes[static_cast<size_t>(courtyard.lightNodes[0])].world *
                               glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
  EXPECT_LT(travel.y, 0.0f);
  EXPECT_GT(travel.z, 0.0f);
  expectBounds(meshNodeBounds(courtyard, "roof"), {-4.25f, 3.0f, -4.25f}, {4.25f, 3.25f, 0.0f});
}

TEST(GltfImport, GlbAndGeneratedAttributes) {
  test::TriangleFile triangle;
  nlohmann::json doc = triangle.json();
  doc["buffers"][0].erase("uri");  // the GLB's BIN chunk
  auto dir = test::scratchDir("glb_import");
  test::write(dir / "triangle.glb", test::makeGlb(doc, triangle.binary()));
  Scene scene = loadGltf(dir / "triangle.glb");
  ASSERT_EQ(scene.triangleCount(), 1u);
  ASSERT_EQ(scene.vertices.size(), 3u);
  for (const Vertex& v : scene.vertices) {
    EXPECT_NEAR(glm::length(v.normal - glm::vec3(0, 0, 1)), 0.0f, 1e-6f);  // generated: counter-clockwise in XY
    EXPECT_NEAR(glm::length(glm::vec3(v.tangent)), 1.0f, 1e-5f);
  }
  EXPECT_EQ(scene.materials.size(), 1u);  // the glTF default material
  EXPECT_EQ(scene.materials[0].metallic, 1.0f);
}

// KHR_materials_unlit (glTF's extension text): the material shows its base colour. The loader makes it an emitter of
// the base colour factor and texture that reflects nothing (black, metallic), keeping the alpha; required or used.
TEST(GltfImport, AnUnlitMaterialBecomesAnEmitterOfItsBaseColourThatReflectsNothing) {
  auto dir = test::scratchDir("unlit");
  nlohmann::json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = {"KHR_materials_unlit"};
  doc["extensionsRequired"] = {"KHR_materials_unlit"};
  doc["images"] = {{{"uri", "quarter.png"}}};
  writePng(dir / "quarter.png", ImageRGBA8{1, 1, {255, 255, 255, 255}});
  doc["textures"] = {{{"source", 0}}};
  doc["materials"] = {{{"pbrMetallicRoughness",
                        {{"baseColorFactor", {0.2, 0.5, 0.8, 0.6}},
                         {"baseColorTexture", {{"index", 0}}},
                         {"metallicFactor", 0.0},
                         {"roughnessFactor", 0.3}}},
                       {"emissiveFactor", {1.0, 0.0, 0.0}},
                       {"alphaMode", "BLEND"},
                       {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}}};
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  test::write(dir / "unlit.gltf", doc.dump());
  Scene scene = loadGltf(dir / "unlit.gltf");
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& m = scene.materials[0];
  EXPECT_EQ(m.emissiveFactor, glm::vec3(0.2f, 0.5f, 0.8f));  // the base colour, not the file's emissive factor
  EXPECT_EQ(m.emissiveStrength, 1.0f);
  EXPECT_EQ(m.emissive.image, 0);   // the base colour texture
  EXPECT_EQ(m.baseColor.image, 0);  // still read, for its alpha
  EXPECT_EQ(m.baseColorFactor, glm::vec4(0.0f, 0.0f, 0.0f, 0.6f));
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_EQ(m.alphaMode, AlphaMode::blend);
  EXPECT_TRUE(scene.lightNodes.empty());  // its emission is the scene's light (a tenth of the sun's or more)
}

// KHR_materials_pbrSpecularGlossiness becomes metallic-roughness, checked against that model's own definitions
// (glTF 2.0 Appendix B): its diffuse colour b (1 - m) and F0 0.04 (1 - m) + b m reproduce the file's diffuse colour
// and specular, and roughness is 1 - glossiness. Factors alone stay factors; textures become new images.
TEST(GltfImport, SpecularGlossinessBecomesMetallicRoughnessWithTheSameDiffuseAndF0) {
  auto dir = test::scratchDir("spec_gloss");
  nlohmann::json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
  doc["extensionsRequired"] = {"KHR_materials_pbrSpecularGlossiness"};
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  auto convert = [&](const nlohmann::json& ext, const char* name) {
    nlohmann::json file = doc;
    file["materials"] = {{{"extensions", {{"KHR_materials_pbrSpecularGlossiness", ext}}}}};
    test::write(dir / name, file.dump());
    Scene scene = loadGltf(dir / name);
    return std::pair<Material, Scene>(scene.materials.at(0), scene);
  };
  struct Case {
    glm::vec3 diffuse, specular;
    float glossiness;
  };
  for (const Case& c : {Case{{0.5f, 0.25f, 0.1f}, glm::vec3(0.04f), 0.7f},   // a dielectric: metallic 0
                        Case{{0.0f, 0.0f, 0.0f}, {0.9f, 0.6f, 0.3f}, 1.0f},  // a metal: metallic 1
                        Case{glm::vec3(0.3f), glm::vec3(0.5f), 0.4f}}) {     // between: grey, so exact
    nlohmann::json ext = {{"diffuseFactor", {c.diffuse.x, c.diffuse.y, c.diffuse.z, 0.8}},
                          {"specularFactor", {c.specular.x, c.specular.y, c.specular.z}},
                          {"glossinessFactor", c.glossiness}};
    Material m = convert(ext, "factors.gltf").first;
    glm::vec3 b = glm::vec3(m.baseColorFactor);
    glm::vec3 diffuse = b * (1.0f - m.metallic), f0 = 0.04f * (1.0f - m.metallic) + b * m.metallic;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(diffuse[k], c.diffuse[k], 1e-5f) << k;
      EXPECT_NEAR(f0[k], c.specular[k], 1e-5f) << k;
    }
    EXPECT_NEAR(m.roughness, 1.0f - c.glossiness, 1e-6f);
    EXPECT_EQ(m.baseColorFactor.w, 0.8f);
    EXPECT_FALSE(m.baseColor.valid());
  }

  // Textures: a 2x1 diffuse (white, black) and a 1x1 specular-glossiness (F0 0.04 in sRGB, glossiness 0.6 in alpha)
  // become a 2x1 base colour (white, black: dielectrics keep their diffuse colour) and a 2x1 metallic-roughness image
  // (metallic 0, roughness 0.4 in G).
  writePng(dir / "diffuse.png", ImageRGBA8{2, 1, {255, 255, 255, 255, 0, 0, 0, 128}});
  uint8_t f0 = static_cast<uint8_t>(std::lround(255.0 * (1.055 * std::pow(0.04, 1.0 / 2.4) - 0.055)));
  uint8_t gloss = static_cast<uint8_t>(std::lround(255.0 * 0.6));
  writePng(dir / "specular.png", ImageRGBA8{1, 1, {f0, f0, f0, gloss}});
  doc["images"] = {{{"uri", "diffuse.png"}}, {{"uri", "specular.png"}}};
  doc["textures"] = {{{"source", 0}}, {{"source", 1}}};
  auto [m, scene] = convert({{"diffuseTexture", {{"index", 0}}},
                             {"specularGlossinessTexture", {{"index", 1}}},
                             {"specularFactor", {1, 1, 1}}},
                            "textures.gltf");
  ASSERT_TRUE(m.baseColor.valid());
  ASSERT_TRUE(m.metallicRoughness.valid());
  const Image& base = scene.images.at(static_cast<size_t>(m.baseColor.image));
  const Image& mr = scene.images.at(static_cast<size_t>(m.metallicRoughness.image));
  ASSERT_EQ(base.width, 2);
  ASSERT_EQ(mr.width, 2);
  const uint8_t wantBase[8] = {255, 255, 255, 255, 0, 0, 0, 128};
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(base.rgba[static_cast<size_t>(i)], wantBase[i], 1) << i;
  for (int x = 0; x < 2; ++x) {
    EXPECT_NEAR(mr.rgba[static_cast<size_t>(4 * x + 1)], std::lround(255.0 * 0.4), 1) << x;  // roughness
    EXPECT_EQ(mr.rgba[static_cast<size_t>(4 * x + 2)], 0) << x;                              // metallic
  }
  EXPECT_EQ(m.baseColorFactor, glm::vec4(1.0f));
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_EQ(m.roughness, 1.0f);
}

// A file that brings no light would render black: it gets Lucent's default sun (one directional light from 50
// degrees up, over the framing camera's shoulder), and only then; a file with a light, or with emissive surfaces that
// give off a tenth of the sun's light or more, is as written.
TEST(GltfImport, AFileWithoutLightGetsTheDefaultSunAndOnlyThen) {
  auto dir = test::scratchDir("default_sun");
  nlohmann::json doc = test::TriangleFile().json();
  test::write(dir / "unlit.gltf", doc.dump());
  Scene unlit = loadGltf(dir / "unlit.gltf");
  ASSERT_EQ(unlit.lightNodes.size(), 1u);
  const Node& node = unlit.nodes[static_cast<size_t>(unlit.lightNodes[0])];
  const Light& sun = unlit.lights[static_cast<size_t>(node.light)];
  EXPECT_EQ(sun.type, LightType::directional);
  EXPECT_EQ(sun.intensity, 3.0f);
  glm::vec3 travel = -glm::vec3(node.world[2]);  // a glTF light shines along its node's -Z
  EXPECT_NEAR(glm::length(travel), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::degrees(std::asin(-travel.y)), 50.0f, 1e-3f);
  EXPECT_LT(travel.z, 0.0f);  // from the +Z side, where the framing camera stands
  // The triangle faces +Z: the sun lights its front.
  EXPECT_GT(glm::dot(-travel, glm::vec3(0, 0, 1)), 0.5f);

  nlohmann::json emissive = doc;
  emissive["materials"] = {{{"emissiveFactor", {1.0, 1.0, 1.0}}}};
  emissive["meshes"][0]["primitives"][0]["material"] = 0;
  test::write(dir / "emissive.gltf", emissive.dump());
  EXPECT_TRUE(loadGltf(dir / "emissive.gltf").lightNodes.empty());

  // Emitters count as the scene's light when they give off at least a tenth of what the sun would bring onto the
  // bounds. The unit right triangle in XY: area 1/2, bounds 1 x 1 seen from the sun at |z| = cos 50 cos 15; the sun
  // brings 3 lux x 0.621 m^2 = 1.86, an emitter of luminance L gives off pi L / 2.
  double seen = std::cos(50.0 * std::numbers::pi / 180.0) * std::cos(15.0 * std::numbers::pi / 180.0);
  double sunPower = 3.0 * seen;
  auto lightsWith = [&](const nlohmann::json& file, const char* name) {
    test::write(dir / name, file.dump());
    return loadGltf(dir / name).lightNodes.size();
  };
  nlohmann::json faint = emissive;
  double faintLuminance = 0.9 * 0.1 * sunPower / (std::numbers::pi / 2.0);  // 90 % of the threshold
  faint["materials"][0]["emissiveFactor"] = {faintLuminance, faintLuminance, faintLuminance};
  EXPECT_EQ(lightsWith(faint, "faint.gltf"), 1u);
  double enough = 1.1 * 0.1 * sunPower / (std::numbers::pi / 2.0);
  faint["materials"][0]["emissiveFactor"] = {enough, enough, enough};
  EXPECT_EQ(lightsWith(faint, "enough.gltf"), 0u);

  // An emissive texture scales the factor by its linear colour where the texcoords put it: a triangle mapped inside
  // the white texel of a 2x2 texture (one white, three black) gives off what its factor says, one mapped inside a
  // black texel nothing, however bright its factor.
  ImageRGBA8 quarter{2, 2, {255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 0, 0, 0, 255}};
  writePng(dir / "quarter.png", quarter);
  auto mapped = [&](float offset) {
    std::string uv;
    for (float v : {0.1f, 0.1f, 0.4f, 0.1f, 0.1f, 0.4f}) {
      float w = v + offset;
      uv.append(reinterpret_cast<const char*>(&w), 4);
    }
    nlohmann::json file = emissive;
    file["buffers"].push_back(
        {{"byteLength", uv.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(uv)}});
    file["bufferViews"].push_back({{"buffer", 1}, {"byteLength", uv.size()}});
    file["accessors"].push_back({{"bufferView", static_cast<int>(file["bufferViews"].size()) - 1},
                                 {"componentType", 5126},
                                 {"count", 3},
                                 {"type", "VEC2"}});
    file["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = static_cast<int>(file["accessors"].size()) - 1;
    file["images"] = {{{"uri", "quarter.png"}}};
    file["textures"] = {{{"source", 0}}};
    file["materials"][0]["emissiveTexture"] = {{"index", 0}};
    return file;
  };
  nlohmann::json white = mapped(0.0f), black = mapped(0.5f);
  white["materials"][0]["emissiveFactor"] = {enough, enough, enough};
  EXPECT_EQ(lightsWith(white, "textured_white.gltf"), 0u);
  black["materials"][0]["emissiveFactor"] = {100.0 * enough, 100.0 * enough, 100.0 * enough};
  EXPECT_EQ(lightsWith(black, "textured_black.gltf"), 1u);

  nlohmann::json lit = doc;
  lit["extensionsUsed"] = {"KHR_lights_punctual"};
  lit["extensions"]["KHR_lights_punctual"]["lights"] = {{{"type", "point"}, {"intensity", 2.0}}};
  lit["nodes"].push_back({{"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
  lit["scenes"][0]["nodes"].push_back(static_cast<int>(lit["nodes"].size()) - 1);
  test::write(dir / "lit.gltf", lit.dump());
  Scene withLight = loadGltf(dir / "lit.gltf");
  ASSERT_EQ(withLight.lights.size(), 1u);
  EXPECT_EQ(withLight.lights[0].type, LightType::point);
}

// KHR_mesh_quantization: 16-bit integer positions scaled by the node, 8-bit normalized normals; without the
// extension integer positions are refused, naming it.
TEST(GltfImport, QuantizedPositionsAndNormalsDecodeWithTheNodesScale) {
  auto dir = test::scratchDir("quantized");
  std::string bin;
  auto put16 = [&](int16_t v) { bin.append(reinterpret_cast<const char*>(&v), 2); };
  // Positions as the extension's files store them: three shorts padded to 8 bytes (strides are multiples of 4).
  for (int vertex = 0; vertex < 3; ++vertex)
    for (int c = 0; c < 4; ++c) put16(static_cast<int16_t>(c < 3 && c == vertex - 1 ? 1000 : 0));
  for (int i = 0; i < 3; ++i) bin += std::string{0, 0, 127, 0};  // normals (0, 0, 1), 4-byte stride
  nlohmann::json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_mesh_quantization"}},
      {"extensionsRequired", {"KHR_mesh_quantization"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}, {"scale", {0.001, 0.001, 0.001}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}}}}}}},
      {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bin)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 24}, {"byteStride", 8}},
        {{"buffer", 0}, {"byteOffset", 24}, {"byteLength", 12}, {"byteStride", 4}}}},
      {"accessors",
       {{{"bufferView", 0},
         {"componentType", 5122},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1000, 1000, 0}}},
        {{"bufferView", 1}, {"componentType", 5120}, {"normalized", true}, {"count", 3}, {"type", "VEC3"}}}},
  };
  test::write(dir / "quantized.gltf", doc.dump());
  Scene scene = loadGltf(dir / "quantized.gltf");
  ASSERT_EQ(scene.vertices.size(), 3u);
  EXPECT_EQ(scene.vertices[1].position, glm::vec3(1000, 0, 0));
  EXPECT_EQ(scene.vertices[2].normal, glm::vec3(0, 0, 1));
  EXPECT_NEAR(scene.bounds.max.x, 1.0f, 1e-6f);  // the node's scale makes it a 1 m triangle
  EXPECT_NEAR(scene.bounds.max.y, 1.0f, 1e-6f);

  doc.erase("extensionsUsed");
  doc.erase("extensionsRequired");
  test::write(dir / "plain.gltf", doc.dump());
  try {
    loadGltf(dir / "plain.gltf");
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("POSITION is not float (8- and 16-bit integer positions need "
                                         "KHR_mesh_quantization)"),
              std::string::npos)
        << e.what();
  }
}

// What a file holds that Lucent does not read says so in a warning, once per kind (docs/GLTF.md).
TEST(GltfImport, WhatIsNotReadIsNamedInAWarning) {
  auto dir = test::scratchDir("not_read");
  nlohmann::json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = {"KHR_materials_transmission", "KHR_lights_punctual"};
  test::write(dir / "not_read.gltf", doc.dump());
  testing::internal::CaptureStderr();
  loadGltf(dir / "not_read.gltf");
  std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_NE(printed.find("uses extension KHR_materials_transmission, which Lucent does not read: ignored"),
            std::string::npos)
      << printed;
  EXPECT_EQ(printed.find("KHR_lights_punctual"), std::string::npos) << printed;  // read, so not named
}

// COLOR_0 (VEC3 here: alpha 1) becomes one RGBA8 per vertex, red in the low byte; a second primitive without colours
// gets white; a file without COLOR_0 stores none. The positions (0,0,0), (1,0,0), (0,1,0) read as colours.
TEST(GltfImport, VertexColoursAreReadAndPrimitivesWithoutThemAreWhite) {
  auto dir = test::scratchDir("colors");
  nlohmann::json doc = test::TriangleFile().json();
  nlohmann::json plain = doc["meshes"][0]["primitives"][0];
  doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 0;
  doc["meshes"][0]["primitives"].push_back(plain);
  test::write(dir / "colors.gltf", doc.dump());
  Scene scene = loadGltf(dir / "colors.gltf");
  ASSERT_EQ(scene.vertices.size(), 6u);
  EXPECT_EQ(scene.colors,
            (std::vector<uint32_t>{0xff000000u, 0xff0000ffu, 0xff00ff00u, 0xffffffffu, 0xffffffffu, 0xffffffffu}));
  test::write(dir / "plain.gltf", test::TriangleFile().json().dump());
  EXPECT_TRUE(loadGltf(dir / "plain.gltf").colors.empty());
  doc["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = doc["meshes"][0]["primitives"][0]["indices"];
  test::write(dir / "scalar.gltf", doc.dump());
  EXPECT_THROW(loadGltf(dir / "scalar.gltf"), Error);  // a SCALAR accessor: COLOR_0 must be VEC3 or VEC4
}

// TEXCOORD_1 is stored only where a material reads it (a texture info's texCoord 1), for every vertex: (0, 0) for a
// primitive without it. The positions (0,0,0), (1,0,0), (0,1,0) read as VEC2 give TEXCOORD_0 (0, 0), (0, 1), (0, 0)
// from the first float and TEXCOORD_1 (0, 0), (1, 0), (0, 0) from the second. A set past 1 warns.
TEST(GltfImport, TexcoordOneIsReadWhereAMaterialReadsIt) {
  auto dir = test::scratchDir("texcoord1");
  ImageRGBA8 pixel{1, 1, {255, 255, 255, 255}};
  writePng(dir / "white.png", pixel);
  nlohmann::json doc = test::TriangleFile().json();
  doc["accessors"].push_back({{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  doc["accessors"].push_back(
      {{"bufferView", 0}, {"byteOffset", 4}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}});
  nlohmann::json plain = doc["meshes"][0]["primitives"][0];
  doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_0"] = 2;
  doc["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = 3;
  doc["meshes"][0]["primitives"].push_back(plain);
  doc["images"] = nlohmann::json::array({{{"uri", "white.png"}}});
  doc["textures"] = nlohmann::json::array({{{"source", 0}}});
  doc["materials"] = nlohmann::json::array(
      {{{"name", "second"}, {"emissiveTexture", {{"index", 0}, {"texCoord", 1}}}, {"emissiveFactor", {1, 1, 1}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  doc["meshes"][0]["primitives"][1]["material"] = 0;
  test::write(dir / "second.gltf", doc.dump());
  testing::internal::CaptureStderr();
  Scene scene = loadGltf(dir / "second.gltf");
  std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(scene.materials[0].emissive.texCoord, 1);
  EXPECT_EQ(scene.materials[0].baseColor.texCoord, 0);
  ASSERT_EQ(scene.vertices.size(), 6u);
  EXPECT_EQ(scene.vertices[1].texcoord, glm::vec2(0.0f, 1.0f));
  EXPECT_EQ(scene.texcoords1, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}}));
  // The second primitive lacks both sets its material reads.
  EXPECT_NE(printed.find("has no TEXCOORD_1, but its material 'second' reads textures there"), std::string::npos)
      << printed;

  doc["materials"][0]["emissiveTexture"]["texCoord"] = 0;
  test::write(dir / "first.gltf", doc.dump());
  EXPECT_TRUE(loadGltf(dir / "first.gltf").texcoords1.empty());  // present in the file, read by nothing

  doc["materials"][0]["emissiveTexture"]["texCoord"] = 2;
  test::write(dir / "third.gltf", doc.dump());
  testing::internal::CaptureStderr();
  Scene third = loadGltf(dir / "third.gltf");
  printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(third.materials[0].emissive.texCoord, 0);
  EXPECT_NE(printed.find("material 'second' emissiveTexture uses TEXCOORD_2; Lucent reads TEXCOORD_0 and TEXCOORD_1"),
            std::string::npos)
      << printed;
}

// Sparse accessors (glTF 2.0 3.6.2.3): a base of zeros (no bufferView) with two of three positions replaced, and
// replacements that name an element past the accessor are refused.
TEST(GltfImport, SparseAccessorsReplaceTheirElements) {
  auto dir = test::scratchDir("sparse");
  std::string bin;
  auto putFloat = [&](float v) { bin.append(reinterpret_cast<const char*>(&v), 4); };
  for (uint16_t index : {uint16_t{1}, uint16_t{2}}) bin.append(reinterpret_cast<const char*>(&index), 2);  // 4 bytes
  for (float v : {1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) putFloat(v);  // values: 24 bytes
  nlohmann::json doc = {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
      {"buffers", {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(bin)}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 4}}, {{"buffer", 0}, {"byteOffset", 4}, {"byteLength", 24}}}},
      {"accessors",
       {{{"componentType", 5126},
         {"count", 3},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}},
         {"sparse",
          {{"count", 2},
           {"indices", {{"bufferView", 0}, {"componentType", 5123}}},
           {"values", {{"bufferView", 1}}}}}}}},
  };
  test::write(dir / "sparse.gltf", doc.dump());
  Scene scene = loadGltf(dir / "sparse.gltf");
  ASSERT_EQ(scene.vertices.size(), 3u);
  EXPECT_EQ(scene.vertices[0].position, glm::vec3(0, 0, 0));
  EXPECT_EQ(scene.vertices[1].position, glm::vec3(1, 0, 0));
  EXPECT_EQ(scene.vertices[2].position, glm::vec3(0, 1, 0));
  EXPECT_EQ(scene.triangleCount(), 1u);

  doc["accessors"][0]["count"] = 2;  // element 2 no longer exists
  doc["accessors"][0]["sparse"]["count"] = 2;
  test::write(dir / "past.gltf", doc.dump());
  try {
    loadGltf(dir / "past.gltf");
    ADD_FAILURE() << "loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("sparse accessor 0 replaces element 2, but it has 2"), std::string::npos)
        << e.what();
  }
}

// EXT_mesh_gpu_instancing: a node's mesh once per instance, at the instance's transform within the node (the
// Khronos SimpleInstancing draws 125 cubes so).
TEST(GltfImport, GpuInstancingDrawsTheMeshOncePerInstance) {
  auto dir = test::scratchDir("instancing");
  test::TriangleFile triangle;
  nlohmann::json doc = triangle.json();
  std::string extra;
  auto putFloat = [&](float v) { extra.append(reinterpret_cast<const char*>(&v), 4); };
  for (float v : {0.0f, 0.0f, 0.0f, 2.0f, 0.0f, 0.0f, 0.0f, 3.0f, 0.0f}) putFloat(v);  // translations
  for (float v : {1.0f, 1.0f, 1.0f, 2.0f, 2.0f, 2.0f, 1.0f, 1.0f, 1.0f}) putFloat(v);  // scales
  doc["buffers"].push_back(
      {{"byteLength", extra.size()}, {"uri", "data:application/octet-stream;base64," + test::base64(extra)}});
  doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 0}, {"byteLength", 36}});
  doc["bufferViews"].push_back({{"buffer", 1}, {"byteOffset", 36}, {"byteLength", 36}});
  size_t views = doc["bufferViews"].size(), accessors = doc["accessors"].size();
  doc["accessors"].push_back({{"bufferView", views - 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  doc["accessors"].push_back({{"bufferView", views - 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
  doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
  doc["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"] = {{"TRANSLATION", accessors},
                                                                            {"SCALE", accessors + 1}};
  test::write(dir / "instanced.gltf", doc.dump());
  Scene scene = loadGltf(dir / "instanced.gltf");
  EXPECT_EQ(scene.meshNodes.size(), 3u);
  EXPECT_EQ(scene.triangleCount(), 3u);
  EXPECT_EQ(scene.bounds.min, glm::vec3(0, 0, 0));
  EXPECT_EQ(scene.bounds.max, glm::vec3(4, 4, 0));  // the scaled instance at x = 2 reaches 4, the raised one y = 4
}

// KHR_texture_transform: offset, rotation and scale become the rows of translation * rotation * scale (the
// extension's matrix), which TextureRef::transformUv applies; a texCoord in the extension replaces the info's.
TEST(GltfImport, TextureTransformsBecomeTheExtensionsMatrix) {
  auto dir = test::scratchDir("texture_transform");
  nlohmann::json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = {"KHR_texture_transform"};
  doc["images"] = {{{"uri", "t.png"}}};
  doc["textures"] = {{{"source", 0}}};
  const double quarter = 1.5707963267948966;
  doc["materials"] = {
      {{"pbrMetallicRoughness",
        {{"baseColorTexture",
          {{"index", 0},
           {"extensions",
            {{"KHR_texture_transform", {{"offset", {0.5, 0.25}}, {"rotation", quarter}, {"scale", {2.0, 3.0}}}}}}}}}}}};
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  ImageRGBA8 pixel{1, 1, {255, 255, 255, 255}};
  writePng(dir / "t.png", pixel);
  test::write(dir / "transformed.gltf", doc.dump());
  Scene scene = loadGltf(dir / "transformed.gltf");
  const TextureRef& ref = scene.materials[0].baseColor;
  // u' = cos sx u + sin sy v + ox, v' = -sin sx u + cos sy v + oy, at a quarter turn: u' = 3 v + 0.5, v' = -2 u + 0.25.
  glm::vec2 uv = ref.transformUv({0.25f, 0.5f});
  EXPECT_NEAR(uv.x, 3 * 0.5f + 0.5f, 1e-5f);
  EXPECT_NEAR(uv.y, -2 * 0.25f + 0.25f, 1e-5f);
  EXPECT_EQ(scene.materials[0].metallicRoughness.transformUv({0.25f, 0.5f}), glm::vec2(0.25f, 0.5f));  // none
}

}  // namespace
}  // namespace lucent
