#include "gpu_test.h"

#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file.h"
#include "scene/gltf_loader.h"

namespace lucent::test {
namespace {
HeadlessContext* context = nullptr;
}

void GpuTest::SetUpTestSuite() {
  if (!context) context = new HeadlessContext(ContextOptions{true, true});
}

void GpuTest::TearDownTestSuite() {
  delete context;
  context = nullptr;
}

void GpuTest::SetUp() { errorsBefore_ = glErrorCount(); }

void GpuTest::TearDown() {
  checkGlError("end of test");
  EXPECT_EQ(glErrorCount(), errorsBefore_) << "GL error: " << lastGlErrorMessage();
}

std::filesystem::path outputDir(const std::string& name) {
  std::filesystem::path dir = std::filesystem::path(LUCENT_TEST_OUTPUT_DIR) / name;
  std::filesystem::create_directories(dir);
  return dir;
}

int SceneBuilder::addMaterial(const Material& material) {
  scene.materials.push_back(material);
  return static_cast<int>(scene.materials.size() - 1);
}

// One mesh node holding one primitive made of `vertices` and `indices` (relative to its first vertex).
static void addMeshNode(Scene& scene, const std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices,
                        int material, const char* name) {
  Primitive primitive;
  primitive.firstVertex = static_cast<uint32_t>(scene.vertices.size());
  primitive.vertexCount = static_cast<uint32_t>(vertices.size());
  primitive.firstIndex = static_cast<uint32_t>(scene.indices.size());
  primitive.indexCount = static_cast<uint32_t>(indices.size());
  primitive.material = material;
  for (const Vertex& v : vertices) primitive.bounds.extend(v.position);
  scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
  scene.indices.insert(scene.indices.end(), indices.begin(), indices.end());
  Mesh mesh;
  mesh.name = name;
  mesh.primitives.push_back(primitive);
  scene.meshes.push_back(mesh);
  Node node;
  node.mesh = static_cast<int>(scene.meshes.size() - 1);
  scene.nodes.push_back(node);
}

void SceneBuilder::addQuad(glm::vec3 center, glm::vec3 u, glm::vec3 v, int material) {
  glm::vec3 normal = glm::normalize(glm::cross(u, v));
  glm::vec4 tangent(glm::normalize(u), 1.0f);
  addMeshNode(scene,
              {Vertex{center - u - v, normal, tangent, {0, 1}}, Vertex{center + u - v, normal, tangent, {1, 1}},
               Vertex{center + u + v, normal, tangent, {1, 0}}, Vertex{center - u + v, normal, tangent, {0, 0}}},
              {0, 1, 2, 0, 2, 3}, material, "quad");
}

void SceneBuilder::addTriangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, int material) {
  addTriangles({{a, b, c}}, material);
}

void SceneBuilder::addTriangles(const std::vector<std::array<glm::vec3, 3>>& triangles, int material,
                                const std::vector<std::array<glm::vec2, 3>>& texcoords) {
  LUCENT_ASSERT(texcoords.empty() || texcoords.size() == triangles.size());
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    glm::vec3 n = glm::cross(t[1] - t[0], t[2] - t[0]);
    n = glm::length(n) > 0.0f ? glm::normalize(n) : glm::vec3(0, 0, 1);
    for (int k = 0; k < 3; ++k) {
      indices.push_back(static_cast<uint32_t>(vertices.size()));
      vertices.push_back(Vertex{t[k], n, glm::vec4(1, 0, 0, 1), texcoords.empty() ? glm::vec2(0) : texcoords[i][k]});
    }
  }
  addMeshNode(scene, vertices, indices, material, "triangles");
}

void SceneBuilder::addBox(glm::vec3 lo, glm::vec3 hi, bool inward, int material) {
  glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
  float s = inward ? -1.0f : 1.0f;
  // Each face: centre, and two half-extent axes whose cross product points outward (times s).
  addQuad(c + glm::vec3(h.x, 0, 0), glm::vec3(0, h.y, 0) * s, glm::vec3(0, 0, h.z), material);
  addQuad(c - glm::vec3(h.x, 0, 0), glm::vec3(0, 0, h.z) * s, glm::vec3(0, h.y, 0), material);
  addQuad(c + glm::vec3(0, h.y, 0), glm::vec3(0, 0, h.z) * s, glm::vec3(h.x, 0, 0), material);
  addQuad(c - glm::vec3(0, h.y, 0), glm::vec3(h.x, 0, 0) * s, glm::vec3(0, 0, h.z), material);
  addQuad(c + glm::vec3(0, 0, h.z), glm::vec3(h.x, 0, 0) * s, glm::vec3(0, h.y, 0), material);
  addQuad(c - glm::vec3(0, 0, h.z), glm::vec3(0, h.y, 0) * s, glm::vec3(h.x, 0, 0), material);
}

static glm::mat4 lookAlong(glm::vec3 position, glm::vec3 direction, glm::vec3 up) {
  // A node transform whose local -Z points along `direction`.
  return glm::inverse(glm::lookAt(position, position + direction, up));
}

void SceneBuilder::addLight(const Light& light, glm::vec3 position, glm::vec3 direction) {
  scene.lights.push_back(light);
  Node node;
  node.light = static_cast<int>(scene.lights.size() - 1);
  glm::vec3 up = std::abs(glm::normalize(direction).y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  node.local = node.world = lookAlong(position, glm::normalize(direction), up);
  scene.nodes.push_back(node);
}

void SceneBuilder::addCamera(const Camera& camera, glm::vec3 position, glm::vec3 target, glm::vec3 up) {
  scene.cameras.push_back(camera);
  Node node;
  node.camera = static_cast<int>(scene.cameras.size() - 1);
  node.local = node.world = lookAlong(position, glm::normalize(target - position), up);
  scene.nodes.push_back(node);
}

Scene SceneBuilder::build() {
  scene.name = scene.source = "test scene";
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    Node& node = scene.nodes[i];
    if (node.mesh < 0) node.world = node.local;
    scene.roots.push_back(static_cast<int>(i));
    if (node.mesh >= 0) {
      scene.meshNodes.push_back(static_cast<int>(i));
      for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives)
        scene.bounds.extend(transformBounds(p.bounds, node.world));
    }
    if (node.camera >= 0) scene.cameraNodes.push_back(static_cast<int>(i));
    if (node.light >= 0) scene.lightNodes.push_back(static_cast<int>(i));
  }
  return scene;
}

// The built-in Cornell box with an animation that slides its short block 20 cm along x over two seconds (key
// times and values in a .bin beside the file).
void writeAnimatedCornellBox(const std::filesystem::path& dir) {
  nlohmann::json doc =
      nlohmann::json::parse(readFile(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets/cornell_box.gltf"));
  int block = -1;
  for (size_t i = 0; i < doc["nodes"].size(); ++i)
    if (doc["nodes"][i].value("name", "") == "short_block") block = static_cast<int>(i);
  if (block < 0) fail("assets/cornell_box.gltf has no node short_block");
  std::vector<float> t = doc["nodes"][static_cast<size_t>(block)]["translation"].get<std::vector<float>>();
  std::vector<float> data = {0.0f, 2.0f, t[0], t[1], t[2], t[0] - 0.2f, t[1], t[2]};
  std::ofstream(dir / "slide.bin", std::ios::binary).write(reinterpret_cast<const char*>(data.data()), 32);
  size_t buffer = doc["buffers"].size(), view = doc["bufferViews"].size(), accessor = doc["accessors"].size();
  doc["buffers"].push_back({{"byteLength", 32}, {"uri", "slide.bin"}});
  doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", 0}, {"byteLength", 8}});
  doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", 8}, {"byteLength", 24}});
  doc["accessors"].push_back({{"bufferView", view},
                              {"componentType", 5126},
                              {"count", 2},
                              {"type", "SCALAR"},
                              {"min", {0.0}},
                              {"max", {2.0}}});
  doc["accessors"].push_back({{"bufferView", view + 1}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}});
  doc["animations"] = {{{"name", "slide"},
                        {"samplers", {{{"input", accessor}, {"output", accessor + 1}}}},
                        {"channels", {{{"sampler", 0}, {"target", {{"node", block}, {"path", "translation"}}}}}}}};
  std::ofstream(dir / "animated.gltf") << doc.dump();
}

}  // namespace lucent::test
