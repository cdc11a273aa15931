// Imports every asset shipped in assets/ and checks what Lucent built against the file's own JSON (read here
// with nlohmann::json, independently of tinygltf and the importer).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/file.h"
#include "scene/gltf_loader.h"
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

}  // namespace
}  // namespace lucent
