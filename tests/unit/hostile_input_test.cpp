// Files made to break the loader (docs/ROBUSTNESS.md): nesting deeper than the JSON parser's stack, uris that point
// outside the scene's folder, inputs that would be quoted whole in an error, node chains longer than a recursion,
// images that one decoder refuses and another would over-read, values that mean nothing. Each is refused with one
// line naming the file and the problem, or loaded with a stated repair.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "core/file.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "test_files.h"

namespace lucent {
namespace {

using nlohmann::json;

// The message of the Error that loading `path` throws ("" if it loads).
std::string loadError(const std::filesystem::path& path) {
  try {
    loadGltf(path);
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// The triangle file with node 0's extras replaced by `extras` (raw JSON text); forGlb: its buffer is the BIN chunk.
std::string withExtras(const std::string& extras, bool forGlb = false) {
  json doc = test::TriangleFile().json();
  if (forGlb) doc["buffers"][0].erase("uri");
  doc["nodes"][0]["extras"] = "EXTRAS";
  std::string text = doc.dump();
  text.replace(text.find("\"EXTRAS\""), 8, extras);
  return text;
}

std::string nested(const std::string& open, const std::string& inner, const std::string& close, int levels) {
  std::string text;
  text.reserve((open.size() + close.size()) * levels + inner.size());
  for (int i = 0; i < levels; ++i) text += open;
  text += inner;
  for (int i = 0; i < levels; ++i) text += close;
  return text;
}

TEST(HostileInput, JsonNestedDeeperThanTheLimitIsRefusedBeforeParsing) {
  // tinygltf converts JSON to its Value type by recursion: 20,000 levels overflowed the stack (a crash).
  auto dir = test::scratchDir("deep_json");
  test::TriangleFile triangle;
  for (auto [open, close] : {std::pair{"[", "]"}, std::pair{"{\"a\":", "}"}}) {
    SCOPED_TRACE(open);
    std::string deep = withExtras(nested(open, "0", close, 20000));
    test::write(dir / "deep.gltf", deep);
    std::string message = loadError(dir / "deep.gltf");
    EXPECT_EQ(message.rfind((dir / "deep.gltf").string() + ": JSON nests 20003 levels deep", 0), 0u) << message;
    EXPECT_NE(message.find("at most 256"), std::string::npos) << message;

    // The same inside a .glb's JSON chunk; 103 levels load.
    test::write(dir / "fine.glb", test::makeGlb(withExtras(nested(open, "0", close, 100), true), triangle.binary()));
    EXPECT_EQ(loadError(dir / "fine.glb"), "");
    test::write(dir / "deep.glb", test::makeGlb(withExtras(nested(open, "0", close, 20000), true), triangle.binary()));
    message = loadError(dir / "deep.glb");
    EXPECT_NE(message.find("JSON nests 20003 levels deep"), std::string::npos) << message;
  }
}

// A scene folder and a folder beside it, under a scratch directory of the test's own (`name`): ctest runs each test
// in a process of its own, in parallel, and a shared directory is emptied by one test while another reads it.
struct OutsideFixture {
  std::filesystem::path dir;
  std::filesystem::path scene = dir / "scene";
  std::filesystem::path secret = dir / "secret";
  test::TriangleFile triangle;

  explicit OutsideFixture(const std::string& name) : dir(test::scratchDir("outside_" + name)) {
    std::filesystem::create_directories(scene / "data");
    std::filesystem::create_directories(secret);
    test::write(secret / "x.bin", triangle.binary());
    test::write(scene / "data" / "x.bin", triangle.binary());
    std::filesystem::create_symlink(secret / "x.bin", scene / "link.bin");
  }
  // The scene file with its buffer at `uri`.
  std::filesystem::path withBuffer(const std::string& uri) const {
    json doc = triangle.json();
    doc["buffers"][0]["uri"] = uri;
    test::write(scene / "s.gltf", doc.dump());
    return scene / "s.gltf";
  }
};

TEST(HostileInput, ASceneReadsOnlyFilesInsideItsOwnFolder) {
  OutsideFixture f("inside_only");
  EXPECT_EQ(loadError(f.withBuffer("data/x.bin")), "");
  EXPECT_EQ(loadError(f.withBuffer("data/../data/x.bin")), "");
  EXPECT_EQ(loadError(f.withBuffer("data%2Fx.bin")), "");
  // Each of these names the secret file, which exists and is a valid buffer: loading it would succeed.
  for (std::string uri : {"../secret/x.bin", "..%2Fsecret%2Fx.bin", "data/..%2F..%2Fsecret/x.bin",
                          "data/../../secret/x.bin", "link.bin"}) {
    SCOPED_TRACE(uri);
    std::string message = loadError(f.withBuffer(uri));
    EXPECT_EQ(message.rfind((f.scene / "s.gltf").string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find("outside the scene's folder"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  // Absolute paths and file: uris are looked up inside the folder, where nothing of that name is.
  for (std::string uri : {(f.secret / "x.bin").string(), "file://" + (f.secret / "x.bin").string(),
                          "file:" + (f.secret / "x.bin").string()}) {
    SCOPED_TRACE(uri);
    EXPECT_NE(loadError(f.withBuffer(uri)), "");
  }
  // Images follow the same rule.
  json doc = f.triangle.json();
  ImageRGBA8 pixel{1, 1, {255, 0, 0, 255}};
  writePng(f.secret / "i.png", pixel);
  doc["images"] = json::array({{{"uri", "../secret/i.png"}}});
  doc["textures"] = json::array({{{"source", 0}}});
  doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  doc["meshes"][0]["primitives"][0]["material"] = 0;
  test::write(f.scene / "image.gltf", doc.dump());
  std::string message = loadError(f.scene / "image.gltf");
  EXPECT_NE(message.find("uri '../secret/i.png' resolves to"), std::string::npos) << message;
}

TEST(HostileInput, AUriMissingFromTheSceneFolderIsNotLookedUpInTheWorkingDirectory) {
  OutsideFixture f("working_directory");
  std::filesystem::path work = f.dir / "work";
  std::filesystem::create_directories(work);
  test::write(work / "only_here.bin", f.triangle.binary());
  std::filesystem::path scene = f.withBuffer("only_here.bin");
  std::filesystem::path previous = std::filesystem::current_path();
  std::filesystem::current_path(work);
  std::string message = loadError(scene);
  std::filesystem::current_path(previous);
  EXPECT_NE(message.find("only_here.bin"), std::string::npos) << message;
  // A scene named by a relative path ("./scene/s.gltf"): the refusal still names the uri.
  f.withBuffer("../secret/x.bin");
  std::filesystem::current_path(f.dir);
  message = loadError("./scene/s.gltf");
  std::filesystem::current_path(previous);
  EXPECT_NE(message.find("uri '../secret/x.bin' resolves to"), std::string::npos) << message;
  // Where the working directory is the scene's folder, the same lookup finds the file inside it.
  std::filesystem::current_path(f.scene);
  test::write(f.scene / "only_here.bin", f.triangle.binary());
  f.withBuffer("only_here.bin");
  message = loadError("s.gltf");
  std::filesystem::current_path(previous);
  EXPECT_EQ(message, "");
}

TEST(HostileInput, ErrorsQuoteAtMostAShortPartOfTheInput) {
  auto dir = test::scratchDir("long_uri");
  json doc = test::TriangleFile().json();
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + std::string(4'000'000, 'A') + "!";
  test::write(dir / "long.gltf", doc.dump());
  std::string message = loadError(dir / "long.gltf");
  EXPECT_NE(message, "");
  EXPECT_LT(message.size(), 500u) << message.substr(0, 500);
  doc["buffers"][0]["uri"] = std::string(100'000, 'b') + ".bin";
  test::write(dir / "long_name.gltf", doc.dump());
  message = loadError(dir / "long_name.gltf");
  EXPECT_NE(message, "");
  EXPECT_LT(message.size(), 500u) << message.substr(0, 500);
}

TEST(HostileInput, AChainOfNodesAsLongAsTheFileLoadsWithoutRecursion) {
  auto dir = test::scratchDir("node_chain");
  json doc = test::TriangleFile().json();
  const int length = 50000;  // a recursive walk of this depth overflows a thread's stack with sanitizers
  json nodes = json::array();
  for (int i = 0; i < length; ++i) {
    json node = {{"translation", {0.0, 0.0, 0.001}}};
    if (i + 1 < length) node["children"] = json::array({i + 1});
    if (i + 1 == length) node["mesh"] = 0;
    nodes.push_back(node);
  }
  doc["nodes"] = nodes;
  test::write(dir / "chain.gltf", doc.dump());
  Scene scene = loadGltf(dir / "chain.gltf");
  ASSERT_EQ(scene.meshNodes.size(), 1u);
  EXPECT_NEAR(scene.nodes[length - 1].world[3].z, 0.001f * length, 0.05f);  // float sums of 50,000 steps
  // A cycle is still a cycle.
  doc["nodes"][length - 1]["children"] = json::array({0});
  test::write(dir / "cycle.gltf", doc.dump());
  EXPECT_NE(loadError(dir / "cycle.gltf").find("is part of a cycle"), std::string::npos);
}

// A PNG of the given chunks (type, data), each with its length and CRC-32 (the PNG specification's, ISO 3309).
std::string pngBytes(const std::vector<std::pair<std::string, std::string>>& chunks) {
  auto be32 = [](uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
                       static_cast<char>(v)};
  };
  std::string out("\x89PNG\r\n\x1a\n", 8);
  for (const auto& [type, data] : chunks) {
    std::string typed = type + data;
    uint32_t crc = 0xffffffffu;
    for (char c : typed) {
      crc ^= static_cast<uint8_t>(c);
      for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
    }
    out += be32(static_cast<uint32_t>(data.size())) + typed + be32(crc ^ 0xffffffffu);
  }
  return out;
}

std::string pngHeader(uint32_t width, uint32_t height) {  // 8-bit RGB, no interlace
  std::string h;
  for (uint32_t v : {width, height})
    for (int shift = 24; shift >= 0; shift -= 8) h += static_cast<char>(v >> shift);
  return h + std::string{8, 2, 0, 0, 0};
}

// A 4x4 RGB PNG whose IDAT holds a damaged zlib stream (a stored block whose length and complement disagree; the
// chunk CRCs are right, so libpng reads the chunk and fails inflating it).
std::string corruptPng() {
  return pngBytes({{"IHDR", pngHeader(4, 4)},
                   {"IDAT", std::string{0x78, 0x01, 0x01, 0x10, 0x00, 0x12, 0x34} + std::string(16, '\x55')},
                   {"IEND", ""}});
}

std::string decodeError(const std::string& bytes, const std::string& name) {
  try {
    decodeImage(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), name);
  } catch (const Error& error) {
    return error.what();
  }
  return "decoded";
}

// Found by the image fuzz target: a 189-byte PNG whose tEXt chunk declared 1,936,523,374 bytes, which libpng
// allocated and cleared before reading (1.9 GB, seconds; the fuzzer's memory limit). And a header whose image its
// compressed data cannot hold (deflate expands at most 1032:1), which a decoder would allocate whole.
TEST(HostileInput, APngChunkOrImageLargerThanTheFileIsRefusedBeforeDecoding) {
  std::string image = pngBytes({{"IHDR", pngHeader(2, 2)}, {"IDAT", std::string(12, '\0')}, {"IEND", ""}});
  std::string hugeText = image.substr(0, 33);  // the signature and IHDR
  hugeText += std::string("\x73\x6d\x00\x6e", 4) + "tEXt" + "Exif:Image";
  EXPECT_EQ(decodeError(hugeText, "t.png"), "t.png: PNG chunk tEXt at byte 33 declares 1936523374 bytes, but 6 remain");
  std::string bomb = pngBytes({{"IHDR", pngHeader(30000, 30000)}, {"IDAT", std::string(100, '\0')}, {"IEND", ""}});
  EXPECT_EQ(decodeError(bomb, "b.png"),
            "b.png: PNG of 30000x30000 needs 2700030000 bytes of scanlines, more than its 100 compressed bytes can "
            "hold");
  std::string cut = image.substr(0, 50);
  EXPECT_NE(decodeError(cut, "c.png").find("c.png: PNG chunk IDAT at byte 33 declares 12 bytes"), std::string::npos);
}

// Found by the image fuzz target: a 1,061-byte JPEG whose frame header declared 16220 x 23644 pixels, which the
// decoder allocated (1.1 GB, out of memory). A real JPEG of the repository passes the same check.
TEST(HostileInput, AJpegLargerThanItsDataCanCodeIsRefusedBeforeDecoding) {
  std::string frame = std::string("\xff\xd8\xff\xc0\x00\x11\x08", 7) + std::string("\x5c\x5c\x3f\x5c", 4) +
                      std::string("\x03\x01\x22\x00\x02\x11\x01\x03\x11\x01", 10) + std::string(400, '\x55');
  EXPECT_EQ(decodeError(frame, "j.jpg"),
            "j.jpg: JPEG of 16220x23644 cannot be held by the 400 bytes that follow its header");
  std::string real = readFile(std::filesystem::path(LUCENT_SOURCE_DIR) / "tests/fuzz/corpus/image/8x8_rgb.jpg");
  Image image = decodeImage(reinterpret_cast<const uint8_t*>(real.data()), real.size(), "8x8_rgb.jpg");
  EXPECT_EQ(image.width, 8);
  EXPECT_EQ(image.height, 8);
}

// Only a JPEG's pixels are used: its metadata segments never reach the decoder (OpenImageIO's IPTC decoder copied
// past the end of a crafted APP13 segment; tests/fuzz/corpus/image/regression_iptc_app13_overread.jpg, run under
// ASan by scripts/test). A real JPEG with a comment and a broken APP13 segment in front decodes to the same pixels.
TEST(HostileInput, AJpegsMetadataDoesNotReachTheDecoder) {
  std::string real = readFile(std::filesystem::path(LUCENT_SOURCE_DIR) / "tests/fuzz/corpus/image/8x8_rgb.jpg");
  std::string comment = std::string("\xff\xfe\x00\x07", 4) + "hello";
  std::string iptc = std::string("\xff\xed\x00\x10", 4) + "Photoshop 3.0" + std::string("\x00", 1);
  std::string padded = real.substr(0, 2) + comment + iptc + real.substr(2);
  Image a = decodeImage(reinterpret_cast<const uint8_t*>(real.data()), real.size(), "a.jpg");
  Image b = decodeImage(reinterpret_cast<const uint8_t*>(padded.data()), padded.size(), "b.jpg");
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.rgba, b.rgba);
  // An impossible segment length before the first scan hides what follows it from the walk but not from libjpeg,
  // which reads on: the image fuzz target's APP0 of length 0 before an APP13 reached OpenImageIO's IPTC decoder,
  // which read past the end (ASan). Refused, naming the segment.
  std::string hidden = real.substr(0, 2) + std::string("\xff\xe0\x00\x00", 4) + iptc + real.substr(2);
  EXPECT_EQ(decodeError(hidden, "c.jpg"), "c.jpg: JPEG segment 0xe0 at byte 2 has length 0 with " +
                                              std::to_string(hidden.size() - 4) +
                                              " bytes left: not a JPEG's structure");
}

TEST(HostileInput, AnImageThatItsFormatRefusesIsNotHandedToOtherDecoders) {
  // A PNG whose chunks fit the file but whose header's CRC is wrong: OpenImageIO's ImageInput::open, once the PNG
  // reader refused it, tried every other reader, and the DPX reader read 2 KiB past the end of the memory buffer
  // (ASan; the asan preset runs this).
  std::string bytes = pngBytes({{"IHDR", pngHeader(4, 4)}, {"tEXt", std::string(2500, '\x7f')}, {"IEND", ""}});
  bytes[29] ^= 0x5a;  // the IHDR chunk's CRC
  EXPECT_EQ(decodeError(bytes, "broken.png").rfind("broken.png: cannot decode image", 0), 0u)
      << decodeError(bytes, "broken.png");
}

TEST(HostileInput, ACorruptPngGivesLucentsOneLineAndNothingFromLibpng) {
  std::string bytes = corruptPng();
  // Everything written to stderr during the decode goes to a file this test reads afterwards.
  std::fflush(stderr);
  FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  int saved = dup(STDERR_FILENO);
  dup2(fileno(sink), STDERR_FILENO);
  std::string message;
  try {
    decodeImage(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "scene.gltf: image 0 (t.png)");
  } catch (const Error& error) {
    message = error.what();
  }
  std::fflush(stderr);
  dup2(saved, STDERR_FILENO);
  close(saved);
  std::rewind(sink);
  char buffer[1024];
  std::string printed(buffer, std::fread(buffer, 1, sizeof(buffer), sink));
  std::fclose(sink);
  EXPECT_EQ(printed, "") << "a library wrote its own line";
  EXPECT_EQ(message.rfind("scene.gltf: image 0 (t.png): cannot decode image", 0), 0u) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

// A Draco extension over bytes that are not a Draco mesh (the triangle's plain positions and indices).
TEST(HostileInput, CompressedGeometryThatDoesNotDecodeIsRefused) {
  auto dir = test::scratchDir("draco");
  json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = json::array({"KHR_draco_mesh_compression"});
  doc["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
  doc["accessors"][0].erase("bufferView");  // as in a Draco file: the data lives in the extension
  doc["meshes"][0]["primitives"][0]["extensions"] = {
      {"KHR_draco_mesh_compression", {{"bufferView", 0}, {"attributes", {{"POSITION", 0}}}}}};
  test::write(dir / "draco.gltf", doc.dump());
  std::string message = loadError(dir / "draco.gltf");
  EXPECT_NE(message.find("draco.gltf: mesh 0 primitive 0 KHR_draco_mesh_compression: the mesh does not decode"),
            std::string::npos)
      << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(HostileInput, CamerasAndLightsThatMeanNothingAreRefusedOrRepaired) {
  auto dir = test::scratchDir("meaningless");
  auto withCamera = [&](const json& camera, const json& node) {
    json doc = test::TriangleFile().json();
    doc["cameras"] = json::array({camera});
    json cameraNode = node;
    cameraNode["camera"] = 0;
    doc["nodes"].push_back(cameraNode);
    doc["scenes"][0]["nodes"].push_back(1);
    test::write(dir / "camera.gltf", doc.dump());
    return dir / "camera.gltf";
  };
  json perspective = {{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}};
  EXPECT_EQ(loadError(withCamera(perspective, json::object())), "");
  json narrow = perspective;
  narrow["perspective"]["yfov"] = 1e-30;
  EXPECT_NE(loadError(withCamera(narrow, json::object())).find("vertical field of view of 1e-30 rad"),
            std::string::npos);
  EXPECT_NE(loadError(withCamera(perspective, {{"scale", {0.0, 0.0, 0.0}}})).find("degenerate transform"),
            std::string::npos);
  json ortho = {{"type", "orthographic"},
                {"orthographic", {{"xmag", -2.0}, {"ymag", 1.0}, {"znear", 0.0}, {"zfar", 10.0}}}};
  Scene scene = loadGltf(withCamera(ortho, json::object()));  // SHOULD NOT be negative: read as its magnitude
  EXPECT_EQ(scene.cameras[0].xmag, 2.0f);

  json doc = test::TriangleFile().json();
  doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
  doc["extensions"] = {
      {"KHR_lights_punctual", {{"lights", json::array({{{"type", "point"}, {"color", {1.0, -0.5, 1.0}}}})}}}};
  doc["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
  test::write(dir / "light.gltf", doc.dump());
  EXPECT_NE(loadError(dir / "light.gltf").find("has colour (1, -0.5, 1)"), std::string::npos);
}

TEST(HostileInput, PropertiesOfTheWrongJsonTypeAreRefusedNotSkipped) {
  // tinygltf skipped a property of the wrong type and used its default: "mesh": "0" drew nothing, silently.
  auto dir = test::scratchDir("wrong_types");
  struct WrongType {
    const char* pointer;  // JSON pointer into the triangle file
    json value;
    const char* expected;
  };
  std::vector<WrongType> cases = {
      {"/nodes/0/mesh", "0", "nodes[0].mesh is string \"0\"; glTF requires an integer >= 0"},
      {"/nodes/0/translation", "1 2 3",
       "nodes[0].translation is string \"1 2 3\"; glTF requires an array of 3 numbers"},
      {"/nodes/0/children", json::array({1.5}), "nodes[0].children is array [1.5]"},
      {"/meshes/0/primitives", json::object({{"a", 1}}), "meshes[0].primitives is object"},
      {"/scenes/0/nodes", "0", "scenes[0].nodes is string"},
      {"/accessors/0/count", "3", "accessors[0].count is string \"3\""},
      {"/accessors/0/type", 3, "accessors[0].type is the integer 3; glTF requires a string"},
      {"/buffers/0/byteLength", true, "buffers[0].byteLength is boolean true"},
      {"/meshes/0/primitives/0/attributes/POSITION", -1, "attributes.POSITION is the integer -1"},
  };
  for (const WrongType& c : cases) {
    SCOPED_TRACE(c.pointer);
    json doc = test::TriangleFile().json();
    doc[json::json_pointer(c.pointer)] = c.value;
    test::write(dir / "wrong.gltf", doc.dump());
    std::string message = loadError(dir / "wrong.gltf");
    EXPECT_EQ(message.rfind((dir / "wrong.gltf").string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
  }
  json doc = test::TriangleFile().json();
  doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {1, 1}}}}}});
  test::write(dir / "short.gltf", doc.dump());
  EXPECT_NE(loadError(dir / "short.gltf").find("(2 elements); glTF requires an array of 4 numbers"), std::string::npos);
  doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {1.0, 1.0, 1.0, 1.0};
  doc["accessors"][0]["byteOffset"] = 0.0;  // JSON Schema's integer: a number without a fraction
  test::write(dir / "fine.gltf", doc.dump());
  EXPECT_EQ(loadError(dir / "fine.gltf"), "");
}

TEST(HostileInput, FilesWithoutASceneOrNodesOrNormalsLoadWithAStatedRepair) {
  auto dir = test::scratchDir("repairs");
  auto warningsOf = [&](const json& doc, Scene* scene = nullptr) {
    test::write(dir / "file.gltf", doc.dump());
    testing::internal::CaptureStderr();
    Scene loaded = loadGltf(dir / "file.gltf");
    if (scene) *scene = loaded;
    return testing::internal::GetCapturedStderr();
  };
  json noScene = test::TriangleFile().json();
  noScene.erase("scene");
  noScene.erase("scenes");
  Scene scene;
  EXPECT_NE(warningsOf(noScene, &scene).find("the file has no scene; showing its 1 node(s) without a parent"),
            std::string::npos);
  EXPECT_EQ(scene.meshNodes.size(), 1u);
  json noNodes = test::TriangleFile().json();
  noNodes["scenes"][0]["nodes"] = json::array();
  EXPECT_NE(warningsOf(noNodes).find("the scene has no nodes: nothing to draw"), std::string::npos);

  // Zero normals (BoxBadNormals): the faces' normal, not an arbitrary +Z. The triangle faces +Z; tilt it to face +X.
  test::TriangleFile tilted;
  tilted.positions = {0, 0, 0, 0, 1, 0, 0, 0, 1};
  json doc = tilted.json();
  std::string bin = tilted.binary() + std::string(36, '\0');  // three zero normals after the indices
  doc["buffers"][0] = {{"byteLength", bin.size()},
                       {"uri", "data:application/octet-stream;base64," + test::base64(bin)}};
  doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", tilted.binary().size()}, {"byteLength", 36}});
  doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 2;
  EXPECT_NE(warningsOf(doc, &scene).find("NORMAL has 3 zero vector(s) of 3; using the faces' normals there"),
            std::string::npos);
  for (const Vertex& v : scene.vertices) EXPECT_NEAR(v.normal.x, 1.0f, 1e-6f);

  // A textured material on a primitive without TEXCOORD_0 (assimp's texcoord_crash.gltf has only TEXCOORD_1).
  json untextured = test::TriangleFile().json();
  ImageRGBA8 pixel{1, 1, {255, 255, 255, 255}};
  writePng(dir / "white.png", pixel);
  untextured["images"] = json::array({{{"uri", "white.png"}}});
  untextured["textures"] = json::array({{{"source", 0}}});
  untextured["materials"] =
      json::array({{{"name", "painted"}, {"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
  untextured["meshes"][0]["primitives"][0]["material"] = 0;
  EXPECT_NE(warningsOf(untextured).find("has no TEXCOORD_0, but its material 'painted' reads textures there"),
            std::string::npos);
}

TEST(HostileInput, AnOutputPathUnderAFileIsAOneLineError) {
  auto dir = test::scratchDir("output_under_file");
  test::write(dir / "file.txt", "a file, not a folder");
  std::string command = std::string(LUCENT_COMMAND) + " render --width 8 --height 8 -o " +
                        (dir / "file.txt" / "out.png").string() + " >/dev/null 2>" + (dir / "err.txt").string();
  int status = std::system(command.c_str());
  std::string err = readFile(dir / "err.txt");
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("cannot create the folder"), std::string::npos) << err;
  EXPECT_EQ(err.find("internal error"), std::string::npos) << err;
}

}  // namespace
}  // namespace lucent
