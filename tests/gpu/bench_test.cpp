// `lucent bench` end to end on llvmpipe: a three-point sweep of the built-in Cornell box at 64x48 against a
// reference rendered by `lucent render` with the first point's settings; the CSV must have the documented columns,
// one row per point, numbers where numbers belong, and near-zero error for the point that equals the reference.
// Bad sweep files give one line naming the file and exit 1; a bad command line exits 2.
#include <sys/wait.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "core/file.h"
#include "gpu_test.h"

namespace lucent {
namespace {

// The point settings the test sweeps stay small so llvmpipe renders each frame in well under a second.
const char* kBase = R"("voxel.resolution": 32, "shadow.resolution": 256)";

int run(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

std::vector<std::string> splitCsv(const std::string& line) {  // the test's fields hold no quotes or commas
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

bool isNumber(const std::string& text) {
  if (text == "inf") return true;  // PSNR of identical images
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

const std::string kBench = std::string(LUCENT_COMMAND) + " bench ";

TEST(BenchCommand, SmallSweepWritesDocumentedCsvAndJson) {
  auto dir = test::outputDir("bench_cli");
  std::filesystem::remove_all(dir / "out");
  // The reference: the first point's settings, as many frames as the bench draws (warm-up + measured).
  std::string render = "cd " + dir.string() + " && " + LUCENT_COMMAND +
                       " render --width 64 --height 48 --frames 4 --set voxel.resolution=32"
                       " --set shadow.resolution=256 -o ref.exr > render.txt 2>&1";
  ASSERT_EQ(run(render), 0) << readFile(dir / "render.txt");
  writeFile(dir / "sweep.json", std::string(R"({"name": "test", "warmup": 2, "frames": 2, "save_images": true,
    "scenes": [{"path": "default", "reference": "ref.exr", "reference_one_bounce": "ref.exr"}],
    "resolutions": [[64, 48]],
    "base": {)") + kBase + R"(},
    "points": [{}, {"cone.diffuseCones": "4"}, {"cone.stepFactor": 1.0}]})");
  std::filesystem::remove(dir / "results.jsonl");
  writeFile(dir / "results.jsonl", "{\"earlier\": \"run\"}\n");
  std::string command =
      "cd " + dir.string() + " && " + kBench + "sweep.json -o out --append results.jsonl > stdout.txt 2> stderr.txt";
  ASSERT_EQ(run(command), 0) << readFile(dir / "stderr.txt");

  std::vector<std::string> lines = splitLines(readFile(dir / "out/results.csv"));
  ASSERT_EQ(lines.size(), 4u) << "a header and one row per point";
  std::vector<std::string> header = splitCsv(lines[0]);
  const std::vector<std::string> leading = {
      "scene", "width", "height", "point", "settings_hash", "cone.diffuseCones", "cone.stepFactor", "total_ms"};
  const std::vector<std::string> trailing = {"memory_mib", "flip", "hdrflip", "relmse",     "smape",    "bias",
                                             "psnr",       "ssim", "flip_1b", "hdrflip_1b", "relmse_1b"};
  ASSERT_GT(header.size(), leading.size() + trailing.size()) << lines[0];
  for (size_t i = 0; i < leading.size(); ++i) EXPECT_EQ(header[i], leading[i]) << lines[0];
  for (size_t i = 0; i < trailing.size(); ++i)
    EXPECT_EQ(header[header.size() - trailing.size() + i], trailing[i]) << lines[0];
  std::regex passColumn("pass_[a-z0-9_]+_ms");
  for (size_t i = leading.size(); i < header.size() - trailing.size(); ++i)
    EXPECT_TRUE(std::regex_match(header[i], passColumn)) << header[i];
  for (const char* pass : {"pass_visibility_buffer_ms", "pass_g_buffer_resolve_ms", "pass_tone_map_ms"})
    EXPECT_NE(std::find(header.begin(), header.end(), pass), header.end()) << pass << " missing from " << lines[0];

  auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  for (size_t row = 1; row < lines.size(); ++row) {
    std::vector<std::string> fields = splitCsv(lines[row]);
    ASSERT_EQ(fields.size(), header.size()) << lines[row];
    EXPECT_EQ(fields[0], "cornell_box");
    EXPECT_EQ(fields[1], "64");
    EXPECT_EQ(fields[2], "48");
    EXPECT_EQ(fields[3], std::to_string(row - 1));
    EXPECT_TRUE(std::regex_match(fields[4], std::regex("[0-9a-f]{16}"))) << fields[4];
    for (const char* name : {"total_ms", "pass_g_buffer_resolve_ms", "memory_mib", "flip", "hdrflip", "relmse", "smape",
                             "bias", "psnr", "ssim", "flip_1b", "hdrflip_1b", "relmse_1b"})
      EXPECT_TRUE(isNumber(fields[column(name)])) << name << " = '" << fields[column(name)] << "' in " << lines[row];
    EXPECT_GT(std::stod(fields[column("total_ms")]), 0.0);
    EXPECT_GT(std::stod(fields[column("memory_mib")]), 0.0);
  }
  std::vector<std::string> first = splitCsv(lines[1]), second = splitCsv(lines[2]);
  EXPECT_EQ(first[column("cone.diffuseCones")], "6");  // the effective value, not only what the point set
  EXPECT_EQ(second[column("cone.diffuseCones")], "4");
  EXPECT_NE(first[4], second[4]) << "different settings, different hashes";
  // Point 0 is the reference's own settings: the same renderer, the same frame. The tolerances absorb nothing but
  // the EXR's half-float rounding of the reference.
  EXPECT_LT(std::stod(first[column("flip")]), 1e-3);
  EXPECT_LT(std::stod(first[column("hdrflip")]), 1e-3);
  EXPECT_LT(std::stod(first[column("relmse")]), 1e-4);
  EXPECT_LT(std::abs(std::stod(first[column("bias")])), 1e-3);
  EXPECT_LT(std::stod(first[column("flip_1b")]), 1e-3);
  EXPECT_GT(std::stod(first[column("ssim")]), 0.999);
  // Four diffuse cones instead of six change the indirect light: measurably, but it is still the same picture.
  EXPECT_GT(std::stod(second[column("relmse")]), std::stod(first[column("relmse")]));

  std::string json = readFile(dir / "out/results.json");
  for (const char* expected :
       {"\"renderer\"", "\"version\"", "\"settings_hash\"", "\"iqr_ms\"", "\"date\"", "\"voxel\"", "\"memory\""})
    EXPECT_NE(json.find(expected), std::string::npos) << expected;
  // The results file keeps what was there and gains a line per point, each naming the commit, the card and the
  // settings, with every pass's median.
  std::vector<std::string> results = splitLines(readFile(dir / "results.jsonl"));
  ASSERT_EQ(results.size(), 4u);
  EXPECT_EQ(results[0], "{\"earlier\": \"run\"}");
  for (size_t i = 1; i < results.size(); ++i)
    for (const char* expected : {"\"commit\":", "\"card\":", "\"driver\":", "\"sweep\":\"test\"", "\"tone map\":",
                                 "\"median_ms\":", "\"total_ms\":", "\"memory_mib\":", "\"settings\":"})
      EXPECT_NE(results[i].find(expected), std::string::npos) << expected << " missing from " << results[i];
  EXPECT_NE(results[2].find("\"cone.diffuseCones\":\"4\""), std::string::npos) << results[2];
  EXPECT_TRUE(std::filesystem::exists(dir / "out/images/cornell_box_64x48_2.exr"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/images/cornell_box_64x48_2.png"));
  std::string progress = readFile(dir / "stderr.txt");
  EXPECT_NE(progress.find("[3/3] cornell_box 64x48 cone.stepFactor=1.0 total"), std::string::npos) << progress;
  EXPECT_NE(progress.find("ETA"), std::string::npos) << progress;
}

// By default the bounce feedback converges before anything is timed (once settled its gathers stop, so no frame
// measures them); "settle": false times the frames that converge it: the Cornell box at 32^3 takes about 19 frames
// to settle, so every one of 1 + 3 frames gathers.
TEST(BenchCommand, SettleFalseTimesTheFramesThatConvergeTheFeedback) {
  auto dir = test::outputDir("bench_settle");
  for (bool settle : {true, false}) {
    std::filesystem::remove_all(dir / "out");
    writeFile(dir / "sweep.json", std::string(R"({"name": "settle", "warmup": 1, "warmup_ms": 0, "frames": 3,
      "settle": )") + (settle ? "true" : "false") +
                                      R"(, "scenes": [{"path": "default"}], "resolutions": [[16, 16]],
      "base": {)" + kBase + "}}");
    std::string command = "cd " + dir.string() + " && " + kBench + "sweep.json -o out --quiet > stdout.txt 2>&1";
    ASSERT_EQ(run(command), 0) << readFile(dir / "stdout.txt");
    nlohmann::json document = nlohmann::json::parse(readFile(dir / "out" / "results.json"));
    EXPECT_EQ(document["settle"], settle);
    const nlohmann::json* bounce = nullptr;
    for (const nlohmann::json& pass : document["points"][0]["passes"])
      if (pass["name"] == "voxel bounce") bounce = &pass;
    if (settle) {
      EXPECT_EQ(bounce, nullptr) << document["points"][0]["passes"].dump();
    } else {
      ASSERT_NE(bounce, nullptr) << document["points"][0]["passes"].dump();
      EXPECT_EQ((*bounce)["frames"], 3);
    }
  }
}

// A sweep scene's "environment" lights it as `lucent render --environment` does: the first point, with the
// reference's own settings, renders the reference's image, and the results name the map.
TEST(BenchCommand, ASweepSceneTakesAnEnvironmentMap) {
  auto dir = test::outputDir("bench_environment");
  std::filesystem::remove_all(dir / "out");
  ImageRGBA32F sky{8, 4, {}};
  for (int row = 0; row < 4; ++row)
    for (int x = 0; x < 8; ++x) sky.pixels.insert(sky.pixels.end(), {row < 2 ? 2.0f : 0.25f, 1.0f, 0.5f, 1.0f});
  writeExr(dir / "sky.exr", sky);
  std::string render = "cd " + dir.string() + " && " + LUCENT_COMMAND +
                       " render --width 64 --height 48 --frames 4 --set voxel.resolution=32"
                       " --set shadow.resolution=256 --environment sky.exr -o ref.exr > render.txt 2>&1";
  ASSERT_EQ(run(render), 0) << readFile(dir / "render.txt");
  writeFile(dir / "sweep.json", std::string(R"({"name": "environment", "warmup": 2, "frames": 2,
    "scenes": [{"path": "default", "reference": "ref.exr", "environment": "sky.exr"}],
    "resolutions": [[64, 48]], "base": {)") +
                                    kBase + R"(}, "points": [{}]})");
  std::string command = "cd " + dir.string() + " && " + kBench + "sweep.json -o out > stdout.txt 2> stderr.txt";
  ASSERT_EQ(run(command), 0) << readFile(dir / "stderr.txt");
  nlohmann::json results = nlohmann::json::parse(readFile(dir / "out/results.json"));
  const nlohmann::json& point = results["points"][0];
  EXPECT_EQ(point["environment"], "sky.exr");
  EXPECT_LT(point["metrics"]["flip"].get<double>(), 1e-3) << point["metrics"].dump();
  // A scene without one records none.
  writeFile(dir / "sweep_plain.json", std::string(R"({"name": "plain", "warmup": 2, "frames": 2,
    "scenes": [{"path": "default", "reference": "ref.exr"}], "resolutions": [[64, 48]], "base": {)") +
                                          kBase + R"(}, "points": [{}]})");
  command = "cd " + dir.string() + " && " + kBench + "sweep_plain.json -o out_plain > stdout.txt 2> stderr.txt";
  ASSERT_EQ(run(command), 0) << readFile(dir / "stderr.txt");
  nlohmann::json plain = nlohmann::json::parse(readFile(dir / "out_plain/results.json"));
  EXPECT_FALSE(plain["points"][0].contains("environment"));
}

// A sweep scene's "animation" plays while the frames are measured: the short block of the animated Cornell box
// moves every frame, so the voxelization (of the block's old and new boxes) runs in each of them, where the same
// scene without it voxelizes only before the warm-up. "add" places another file's scene into it: the results name
// both, and the added scene's animation follows the file's own in the list.
TEST(BenchCommand, AnAnimatedSweepSceneMovesEveryMeasuredFrame) {
  auto dir = test::outputDir("bench_animation");
  test::writeAnimatedCornellBox(dir);
  auto voxelizeFrames = [&](const std::string& scene) {
    std::filesystem::remove_all(dir / "out");
    writeFile(dir / "sweep.json", R"({"name": "animated", "warmup": 1, "warmup_ms": 0, "frames": 3, "scenes": [)" +
                                      scene + R"(], "resolutions": [[16, 16]], "base": {)" + kBase + "}}");
    std::string command = "cd " + dir.string() + " && " + kBench + "sweep.json -o out --quiet > stdout.txt 2>&1";
    EXPECT_EQ(run(command), 0) << readFile(dir / "stdout.txt");
    nlohmann::json document = nlohmann::json::parse(readFile(dir / "out" / "results.json"));
    int frames = 0;
    for (const nlohmann::json& pass : document["points"][0]["passes"])
      if (pass["name"] == "voxelize") frames = pass["frames"].get<int>();
    return std::make_pair(frames, document["points"][0]["scene"].get<std::string>());
  };
  EXPECT_EQ(voxelizeFrames(R"({"path": "animated.gltf", "animation": 0})").first, 3);
  EXPECT_EQ(voxelizeFrames(R"({"path": "animated.gltf"})").first, 0);
  auto [frames, name] = voxelizeFrames(
      R"({"path": "default", "add": [{"path": "animated.gltf", "translation": [0, 0, -3], "scale": 0.5}], "animation": 0})");
  EXPECT_EQ(frames, 3);
  EXPECT_EQ(name, "cornell_box+animated");
}

TEST(BenchCommand, BadSweepFilesGiveOneLineNamingTheFile) {
  auto dir = test::outputDir("bench_cli_errors");
  std::filesystem::remove_all(dir / "out");
  struct Case {
    std::string name, contents, expected;
  };
  const std::string scene = R"("scenes": [{"path": "default"}], "resolutions": [[16, 16]])";
  // An 8x8 reference used at 16x16.
  ImageRGBA32F small{8, 8, std::vector<float>(8 * 8 * 4, 0.5f)};
  writeExr(dir / "small.exr", small);
  std::vector<Case> cases = {
      {"malformed.json", "{\"scenes\": [", "not valid JSON"},
      {"unknown_key.json", "{" + scene + R"(, "points": [{"voxel.nonsense": 1}]})", "voxel.nonsense"},
      {"bad_value.json", "{" + scene + R"(, "grid": {"voxel.resolution": [48]}})", "voxel.resolution"},
      {"missing_scene.json", R"({"scenes": [{"path": "no/such/scene.gltf"}]})", "no/such/scene.gltf"},
      {"missing_reference.json", R"({"scenes": [{"path": "default", "reference": "nothing.exr"}]})", "nothing.exr"},
      {"bad_settle.json", "{" + scene + R"(, "settle": 1})", "\"settle\" must be true or false"},
      {"bad_add.json", R"({"scenes": [{"path": "default", "add": [{"path": "x.glb", "turn": 3}]}]})",
       "unknown member \"turn\" of an added scene"},
      {"wrong_size.json", R"({"scenes": [{"path": "default", "reference": "small.exr"}], "resolutions": [[16, 16]]})",
       "small.exr is 8x8 but is used at 16x16"},
  };
  for (const Case& c : cases) {
    writeFile(dir / c.name, c.contents);
    std::string command = "cd " + dir.string() + " && " + kBench + c.name + " -o out 2> stderr.txt";
    EXPECT_EQ(run(command), 1) << c.name;
    std::vector<std::string> lines = splitLines(readFile(dir / "stderr.txt"));
    ASSERT_EQ(lines.size(), 1u) << c.name << ":\n" << readFile(dir / "stderr.txt");
    EXPECT_NE(lines[0].find(c.name), std::string::npos) << lines[0];
    EXPECT_NE(lines[0].find(c.expected), std::string::npos) << lines[0];
  }
  // Reference sizes are checked before the first frame: no output directory is made.
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
  // An animation the scene lacks is found once the scene is loaded.
  writeFile(dir / "bad_animation.json",
            R"({"scenes": [{"path": "default", "animation": 2}], "resolutions": [[16, 16]]})");
  EXPECT_EQ(run("cd " + dir.string() + " && " + kBench + "bad_animation.json -o out --quiet 2> stderr.txt"), 1);
  std::vector<std::string> lines = splitLines(readFile(dir / "stderr.txt"));
  ASSERT_EQ(lines.size(), 1u) << readFile(dir / "stderr.txt");
  EXPECT_NE(lines[0].find("bad_animation.json: scene cornell_box has 0 animation(s), not animation 2"),
            std::string::npos)
      << lines[0];
  EXPECT_EQ(run("cd " + dir.string() + " && " + kBench + "does_not_exist.json 2> stderr.txt"), 1);
  EXPECT_NE(readFile(dir / "stderr.txt").find("does_not_exist.json"), std::string::npos);
  EXPECT_EQ(run(kBench + "2> /dev/null"), 2);
  EXPECT_EQ(run(kBench + "a.json b.json 2> /dev/null"), 2);
  EXPECT_EQ(run(kBench + "a.json --frobnicate 2> /dev/null"), 2);
  EXPECT_EQ(run(kBench + "--help > /dev/null"), 0);
}

}  // namespace
}  // namespace lucent
