// Compressed glTF geometry (scene/gltf_compression.h): files written here with the libraries' own encoders
// (meshoptimizer's vertex, index and octahedral filter codecs; Draco's mesh encoder, tests/draco) load as the same
// geometry uncompressed, within the codecs' stated precision; data that does not decode is refused in one line.
#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/error.h"
#include "draco_encoder.h"
#include "scene/gltf_loader.h"
#include "test_files.h"

namespace lucent {
namespace {

using nlohmann::json;

// A unit quad in the XY plane, two triangles, facing +Z but for normals tilted per vertex (to see them decode).
const std::vector<float> kPositions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
const std::vector<float> kNormals = {0.6f, 0, 0.8f, 0, 0.6f, 0.8f, -0.6f, 0, 0.8f, 0, 0, 1};
const std::vector<uint32_t> kIndices = {0, 1, 2, 0, 2, 3};

std::string bytesOf(const void* data, size_t size) { return std::string(static_cast<const char*>(data), size); }

// The file's BIN chunk holds the compressed streams; buffer 1 is the uncompressed fallback, which has no bytes.
struct MeshoptFile {
  std::string bin;
  json views = json::array();
  size_t fallbackBytes = 0;

  // A compressed view of `count` elements of `stride` bytes; returns its index.
  int add(const std::string& compressed, size_t count, size_t stride, const char* mode, const char* filter) {
    size_t offset = bin.size();
    bin += compressed;
    bin.append((4 - bin.size() % 4) % 4, '\0');
    json view = {{"buffer", 1}, {"byteOffset", fallbackBytes}, {"byteLength", count * stride}};
    if (std::string(mode) == "ATTRIBUTES") view["byteStride"] = stride;
    view["extensions"]["EXT_meshopt_compression"] = {
        {"buffer", 0},          {"byteOffset", offset}, {"byteLength", compressed.size()},
        {"byteStride", stride}, {"count", count},       {"mode", mode},
        {"filter", filter}};
    fallbackBytes += count * stride;
    views.push_back(view);
    return static_cast<int>(views.size()) - 1;
  }
};

json meshoptDocument(MeshoptFile& file) {
  std::vector<unsigned char> positions(meshopt_encodeVertexBufferBound(4, 12));
  positions.resize(meshopt_encodeVertexBuffer(positions.data(), positions.size(), kPositions.data(), 4, 12));
  std::vector<float> normals4;
  for (size_t i = 0; i < 4; ++i)
    normals4.insert(normals4.end(), {kNormals[3 * i], kNormals[3 * i + 1], kNormals[3 * i + 2], 0.0f});
  std::vector<int8_t> octahedral(16);
  meshopt_encodeFilterOct(octahedral.data(), 4, 4, 8, normals4.data());
  std::vector<unsigned char> normals(meshopt_encodeVertexBufferBound(4, 4));
  normals.resize(meshopt_encodeVertexBuffer(normals.data(), normals.size(), octahedral.data(), 4, 4));
  std::vector<unsigned char> indices(meshopt_encodeIndexBufferBound(6, 4));
  indices.resize(meshopt_encodeIndexBuffer(indices.data(), indices.size(), kIndices.data(), 6));
  int p = file.add(bytesOf(positions.data(), positions.size()), 4, 12, "ATTRIBUTES", "NONE");
  int n = file.add(bytesOf(normals.data(), normals.size()), 4, 4, "ATTRIBUTES", "OCTAHEDRAL");
  int i = file.add(bytesOf(indices.data(), indices.size()), 6, 2, "TRIANGLES", "NONE");
  return {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
      {"extensionsRequired", {"EXT_meshopt_compression", "KHR_mesh_quantization"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}}}}}}},
      {"buffers",
       {{{"byteLength", file.bin.size()}},
        {{"byteLength", file.fallbackBytes}, {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}},
      {"bufferViews", file.views},
      {"accessors",
       {{{"bufferView", p},
         {"componentType", 5126},
         {"count", 4},
         {"type", "VEC3"},
         {"min", {0, 0, 0}},
         {"max", {1, 1, 0}}},
        {{"bufferView", n}, {"componentType", 5120}, {"normalized", true}, {"count", 4}, {"type", "VEC3"}},
        {{"bufferView", i}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
  };
}

TEST(GltfCompression, MeshoptBufferViewsDecodeToTheGeometryTheyCompress) {
  auto dir = test::scratchDir("meshopt_quad");
  MeshoptFile file;
  json doc = meshoptDocument(file);
  test::write(dir / "quad.glb", test::makeGlb(doc, file.bin));
  Scene scene = loadGltf(dir / "quad.glb");
  ASSERT_EQ(scene.vertices.size(), 4u);
  EXPECT_EQ(scene.indices, kIndices);
  for (size_t v = 0; v < 4; ++v)
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(scene.vertices[v].position[c], kPositions[3 * v + c]) << v;
      // 8-bit octahedral coordinates, then 8-bit normalized components: within a few hundredths.
      EXPECT_NEAR(scene.vertices[v].normal[c], kNormals[3 * v + c], 0.02f) << v << " " << c;
    }

  // The same in a .gltf, its compressed buffer a data URI.
  json embedded = doc;
  embedded["buffers"][0]["uri"] = "data:application/octet-stream;base64," + test::base64(file.bin);
  test::write(dir / "quad.gltf", embedded.dump());
  Scene text = loadGltf(dir / "quad.gltf");
  ASSERT_EQ(text.vertices.size(), 4u);
  EXPECT_EQ(text.indices, kIndices);
  EXPECT_EQ(text.vertices[2].position, scene.vertices[2].position);

  // Damaged streams and views that do not fit are one-line errors naming the file and the view.
  auto refusal = [&](const json& broken, const std::string& bin, const char* name) {
    test::write(dir / name, test::makeGlb(broken, bin));
    try {
      loadGltf(dir / name);
    } catch (const Error& e) {
      std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
      EXPECT_NE(message.find(name), std::string::npos) << message;
      return message;
    }
    ADD_FAILURE() << name << " loaded";
    return std::string();
  };
  std::string damaged = file.bin;
  for (size_t k = 0; k < 8; ++k) damaged[k] = static_cast<char>(0xff);  // the position stream's header
  EXPECT_NE(refusal(doc, damaged, "damaged.glb").find("bufferView 0 EXT_meshopt_compression"), std::string::npos);
  json outside = doc;
  outside["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["byteLength"] = 1 << 20;
  EXPECT_NE(refusal(outside, file.bin, "outside.glb").find("lie outside buffer 0"), std::string::npos);
  json stride = doc;
  stride["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["byteStride"] = 6;
  EXPECT_NE(refusal(stride, file.bin, "stride.glb").find("byteStride 6"), std::string::npos);
}

// Draco: the quad's positions (quantized to 16 bits) and texcoords (12 bits), edgebreaker-coded. Draco may reorder
// points and faces, so each decoded triangle must match one of the quad's, corners in the same cyclic order.
TEST(GltfCompression, DracoPrimitivesDecodeToTheGeometryTheyCompress) {
  auto dir = test::scratchDir("draco_quad");
  std::vector<std::array<float, 5>> corners;
  for (uint32_t index : kIndices) {
    const float* p = &kPositions[3 * index];
    corners.push_back({p[0], p[1], p[2], p[0], 1.0f - p[1]});
  }
  uint32_t positionId = 0, texcoordId = 0;
  std::string encoded = test::encodeDracoTriangles(corners, 16, 12, &positionId, &texcoordId);
  ASSERT_FALSE(encoded.empty());
  std::string bin = encoded;
  bin.append((4 - bin.size() % 4) % 4, '\0');
  json doc = {
      {"asset", {{"version", "2.0"}}},
      {"extensionsUsed", {"KHR_draco_mesh_compression"}},
      {"extensionsRequired", {"KHR_draco_mesh_compression"}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"meshes",
       {{{"primitives",
          {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}},
            {"indices", 2},
            {"extensions",
             {{"KHR_draco_mesh_compression",
               {{"bufferView", 0}, {"attributes", {{"POSITION", positionId}, {"TEXCOORD_0", texcoordId}}}}}}}}}}}}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews", {{{"buffer", 0}, {"byteLength", encoded.size()}}}},
      {"accessors",
       {{{"componentType", 5126}, {"count", 4}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
        {{"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
        {{"componentType", 5125}, {"count", 6}, {"type", "SCALAR"}}}},
  };
  test::write(dir / "quad.glb", test::makeGlb(doc, bin));
  Scene scene = loadGltf(dir / "quad.glb");
  ASSERT_EQ(scene.indices.size(), 6u);
  const float step = 1.0f / 65535.0f, uvStep = 1.0f / 4095.0f;  // the quantization steps over the unit range
  for (size_t f = 0; f < 2; ++f) {
    bool matched = false;
    for (size_t g = 0; g < 2 && !matched; ++g)
      for (size_t rotation = 0; rotation < 3 && !matched; ++rotation) {
        bool same = true;
        for (size_t k = 0; k < 3; ++k) {
          const Vertex& v = scene.vertices[scene.indices[3 * f + k]];
          const float* want = &kPositions[3 * kIndices[3 * g + (k + rotation) % 3]];
          for (int c = 0; c < 3; ++c) same = same && std::abs(v.position[c] - want[c]) <= step;
          same =
              same && std::abs(v.texcoord.x - want[0]) <= uvStep && std::abs(v.texcoord.y - (1.0f - want[1])) <= uvStep;
        }
        matched = same;
      }
    EXPECT_TRUE(matched) << "decoded triangle " << f;
  }

  json damaged = doc;  // the mesh cut in half
  damaged["bufferViews"][0]["byteLength"] = encoded.size() / 2;
  test::write(dir / "damaged.glb", test::makeGlb(damaged, bin));
  try {
    loadGltf(dir / "damaged.glb");
    ADD_FAILURE() << "a damaged Draco mesh loaded";
  } catch (const Error& e) {
    std::string message = e.what();
    EXPECT_NE(message.find("damaged.glb: mesh 0 primitive 0 KHR_draco_mesh_compression"), std::string::npos) << message;
  }
  json missing = doc;
  missing["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 99;
  test::write(dir / "missing.glb", test::makeGlb(missing, bin));
  EXPECT_THROW(loadGltf(dir / "missing.glb"), Error);  // no Draco attribute 99
}

}  // namespace
}  // namespace lucent
