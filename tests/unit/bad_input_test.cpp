// Bad input never crashes: every broken file gives an Error whose one-line message names the file and the problem,
// and `lucent render` prints that line and exits with status 1. Each file is made here by breaking a valid one.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "core/error.h"
#include "core/file.h"
#include "scene/gltf_loader.h"
#include "test_files.h"

namespace lucent {
namespace {

using nlohmann::json;

struct Case {
  std::string name;  // file name written into the scratch directory
  std::string contents;
  std::string expected;  // a fragment of the message that says what is wrong
};

std::vector<Case> badFiles() {
  test::TriangleFile triangle;
  std::vector<Case> cases;
  std::string valid = triangle.json().dump();

  cases.push_back({"malformed.gltf", "{ \"asset\": { \"version\": \"2.0\" }, \"nodes\": [ {", "not valid JSON"});
  cases.push_back({"truncated.gltf", valid.substr(0, valid.size() / 2), "not valid JSON"});
  cases.push_back({"empty.gltf", "", ""});
  cases.push_back({"not_gltf.glb", "this is not a binary glTF", "not a binary glTF"});
  {
    json doc = triangle.json();
    doc["accessors"][0]["count"] = 1000;  // past the end of its bufferView
    cases.push_back({"accessor_out_of_range.gltf", doc.dump(), "reads past the end of bufferView 0"});
  }
  {
    json doc = triangle.json();
    doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 7;
    cases.push_back({"accessor_index.gltf", doc.dump(), "refers to accessor 7, but the file has 2"});
  }
  {
    json doc = triangle.json();
    doc["bufferViews"][1]["byteOffset"] = 4096;
    cases.push_back({"bufferview_out_of_range.gltf", doc.dump(), "lies outside buffer 0"});
  }
  {
    test::TriangleFile bad;
    bad.indices = {0, 1, 99};
    cases.push_back({"index_out_of_range.gltf", bad.json().dump(), "index 2 is 99, but the primitive has 3 vertices"});
  }
  {
    json doc = triangle.json();
    doc["buffers"][0]["uri"] = "missing.bin";
    cases.push_back({"missing_buffer.gltf", doc.dump(), "missing.bin"});
  }
  {
    json doc = triangle.json();
    doc["images"] = json::array({{{"uri", "missing.png"}}});
    doc["textures"] = json::array({{{"source", 0}}});
    doc["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
    doc["meshes"][0]["primitives"][0]["material"] = 0;
    cases.push_back({"missing_image.gltf", doc.dump(), "missing.png"});
  }
  {
    json doc = triangle.json();
    doc["images"] = json::array({{{"uri", "data:image/png;base64," + test::base64("not a png at all")}}});
    cases.push_back({"corrupt_image.gltf", doc.dump(), "not a PNG or JPEG image"});
  }
  {
    test::TriangleFile bad;
    bad.positions[4] = std::numeric_limits<float>::quiet_NaN();
    cases.push_back({"nan_vertex.gltf", bad.json().dump(), "POSITION 1 is not finite"});
  }
  {
    test::TriangleFile bad;
    bad.positions[6] = std::numeric_limits<float>::infinity();
    cases.push_back({"inf_vertex.gltf", bad.json().dump(), "POSITION 2 is not finite"});
  }
  {
    json doc = triangle.json();
    doc["extensionsUsed"] = json::array({"KHR_texture_basisu"});
    doc["extensionsRequired"] = json::array({"KHR_texture_basisu"});
    cases.push_back({"required_extension.gltf", doc.dump(), "requires unsupported extension KHR_texture_basisu"});
  }
  {
    json doc = triangle.json();
    doc["nodes"] = json::array({{{"children", json::array({1})}}, {{"children", json::array({0})}}});
    doc["scenes"][0]["nodes"] = json::array({0});
    cases.push_back({"node_cycle.gltf", doc.dump(), "cycle"});
  }
  {
    json doc = triangle.json();
    doc["nodes"][0]["mesh"] = 3;
    cases.push_back({"mesh_index.gltf", doc.dump(), "refers to mesh 3, but the file has 1"});
  }
  {
    json doc = triangle.json();
    doc["meshes"][0]["primitives"][0]["material"] = 5;
    cases.push_back({"material_index.gltf", doc.dump(), "refers to material 5, but the file has 0"});
  }
  {
    json doc = triangle.json();
    doc["extensionsUsed"] = json::array({"KHR_lights_punctual"});
    doc["extensions"] = {{"KHR_lights_punctual",
                          {{"lights", json::array({{{"type", "spot"},
                                                    {"spot", {{"innerConeAngle", 1.0}, {"outerConeAngle", 0.5}}}}})}}}};
    doc["nodes"][0]["extensions"] = {{"KHR_lights_punctual", {{"light", 0}}}};
    cases.push_back({"bad_spot.gltf", doc.dump(), "invalid cone angles"});
  }
  return cases;
}

TEST(BadInput, MissingFile) {
  try {
    loadGltf("/nonexistent/scene.gltf");
    FAIL();
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/scene.gltf: file not found");
  }
}

TEST(BadInput, EachBrokenFileGivesAnErrorNamingFileAndProblem) {
  auto dir = test::scratchDir("bad_input");
  for (const Case& c : badFiles()) {
    SCOPED_TRACE(c.name);
    auto path = dir / c.name;
    test::write(path, c.contents);
    try {
      loadGltf(path);
      ADD_FAILURE() << "loaded without error";
    } catch (const Error& error) {
      std::string message = error.what();
      EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(c.expected), std::string::npos) << message;
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(BadInput, EveryTruncationOfAGlbIsAnError) {
  test::TriangleFile triangle;
  json doc = triangle.json();
  doc["buffers"][0].erase("uri");
  std::string glb = test::makeGlb(doc, triangle.binary());
  auto dir = test::scratchDir("bad_glb");
  for (size_t length = 0; length < glb.size(); length += 3) {
    auto path = dir / ("truncated_" + std::to_string(length) + ".glb");
    test::write(path, glb.substr(0, length));
    EXPECT_THROW(loadGltf(path), Error) << length;
  }
}

TEST(BadInput, RandomCorruptionsOfTheCornellBoxLoadOrFailCleanly) {
  // Byte flips, deletions and truncations (fixed seed): each either loads into a consistent scene or throws Error.
  // Anything else (a crash, an ASan report, another exception type) fails the test.
  std::string valid = readFile(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets/cornell_box.gltf");
  std::mt19937 random(1234);
  auto dir = test::scratchDir("corrupt");
  int failures = 0;
  for (int i = 0; i < 300; ++i) {
    std::string bytes = valid;
    int kind = i % 3;
    std::uniform_int_distribution<size_t> position(0, bytes.size() - 1);
    if (kind == 0) {
      for (int flips = 0; flips < 4; ++flips) bytes[position(random)] = static_cast<char>(32 + random() % 95);
    } else if (kind == 1) {
      size_t at = position(random);
      bytes.erase(at, std::min<size_t>(1 + random() % 64, bytes.size() - at));
    } else {
      bytes.resize(position(random));
    }
    auto path = dir / "corrupt.gltf";
    test::write(path, bytes);
    try {
      Scene scene = loadGltf(path);
      for (const Primitive& p : [&] {
             std::vector<Primitive> all;
             for (const Mesh& m : scene.meshes) all.insert(all.end(), m.primitives.begin(), m.primitives.end());
             return all;
           }()) {
        ASSERT_LE(p.firstIndex + p.indexCount, scene.indices.size());
        for (uint32_t k = 0; k < p.indexCount; ++k) ASSERT_LT(scene.indices[p.firstIndex + k], p.vertexCount);
      }
    } catch (const Error& error) {
      ++failures;
      EXPECT_EQ(std::string(error.what()).rfind(path.string(), 0), 0u) << error.what();
    }
  }
  EXPECT_GT(failures, 100);  // most corruptions must be caught, not silently accepted
}

// Runs `lucent render FILE` and returns (exit status, stderr).
std::pair<int, std::string> runLucent(const std::string& arguments, const std::filesystem::path& stderrFile) {
  std::string command = std::string(LUCENT_COMMAND) + " " + arguments + " >/dev/null 2>" + stderrFile.string();
  int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(stderrFile)};
}

TEST(BadInput, RenderCommandPrintsOneLineAndExitsNonZero) {
  auto dir = test::scratchDir("bad_input_cli");
  std::vector<Case> cases = badFiles();
  cases.push_back({"absent.gltf", "", "file not found"});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto path = dir / c.name;
    if (c.name != "absent.gltf") test::write(path, c.contents);
    auto [status, err] = runLucent("render " + path.string() + " -o " + (dir / "out.png").string(), dir / "stderr.txt");
    EXPECT_EQ(status, 1);
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_NE(err.find(path.string()), std::string::npos) << err;
    EXPECT_NE(err.find(c.expected), std::string::npos) << err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out.png"));
}

TEST(BadInput, BadCommandLinesAndSettingsFiles) {
  auto dir = test::scratchDir("bad_cli");
  EXPECT_EQ(runLucent("render --width 0", dir / "e.txt").first, 2);
  EXPECT_EQ(runLucent("render --bogus", dir / "e.txt").first, 2);
  EXPECT_EQ(runLucent("render -o out.jpg", dir / "e.txt").first, 2);
  EXPECT_EQ(runLucent("frobnicate", dir / "e.txt").first, 2);
  test::write(dir / "bad.json", "{\"shadow\": {\"resolution\": 3}}");
  auto [status, err] = runLucent("render --settings " + (dir / "bad.json").string(), dir / "e.txt");
  EXPECT_EQ(status, 1);
  EXPECT_NE(err.find("bad.json: shadow.resolution = 3 is outside [256, 8192]"), std::string::npos) << err;
  auto [status2, err2] = runLucent("render --set shadow.resolutoin=512", dir / "e.txt");
  EXPECT_EQ(status2, 1);
  EXPECT_NE(err2.find("unknown setting 'shadow.resolutoin'"), std::string::npos) << err2;
  // --sky needs the file's own sun; with --environment it would be a second environment; --time an animation.
  auto [status3, err3] = runLucent("render --sky", dir / "e.txt");
  EXPECT_EQ(status3, 1);
  EXPECT_NE(err3.find("<built-in>: the scene has no directional light for a sky to belong to"), std::string::npos)
      << err3;
  EXPECT_EQ(runLucent("render --sky --environment sky.exr", dir / "e.txt").first, 2);
  auto [status4, err4] = runLucent("render --time 1", dir / "e.txt");
  EXPECT_EQ(status4, 2);
  EXPECT_NE(err4.find("--time: <built-in> has no animation of its nodes"), std::string::npos) << err4;
  EXPECT_EQ(runLucent("render --time 1e40", dir / "e.txt").first, 2);    // not a finite float
  EXPECT_EQ(runLucent("render --animation 1", dir / "e.txt").first, 2);  // without --time
}

}  // namespace
}  // namespace lucent
