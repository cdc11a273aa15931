// lucent bench: runs a sweep file (scenes x resolutions x setting points), and for each point records per-pass GPU
// times (median and spread over the measured frames), GPU memory and, where a reference image is given, the image
// metrics of engine/metrics; writes results.csv and results.json, and with --append adds one JSON line per point to
// a results file that keeps every run (bench/results.jsonl: docs/BENCHMARKS.md's figures come from it through
// scripts/bench_tables.py). docs/BENCHMARKS.md documents the sweep schema and the columns; scripts/plot_bench.py
// draws the CSV.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "cli.h"
#include "core/error.h"
#include "core/file.h"
#include "gl/debug.h"
#include "metrics/image_metrics.h"
#include "platform/gl_context.h"
#include "platform/gl_info.h"
#include "render/animation_player.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/compose.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "sweep.h"

namespace lucent::app {

using nlohmann::json;
namespace fs = std::filesystem;

static const char* kBenchHelp =
    R"(usage: lucent bench SWEEP.json [-o DIR] [--append RESULTS.jsonl] [--set KEY=VALUE ...]

Runs every point of SWEEP.json (scenes x resolutions x setting points): for each, a fresh renderer draws `warmup`
frames, then `frames` measured frames; records per-pass GPU times (median, min, max, interquartile range), GPU
memory and, when the scene has a reference image, FLIP, HDR-FLIP, relMSE, SMAPE, bias, PSNR and SSIM against it.
Writes DIR/results.csv (one row per point) and DIR/results.json (the same plus the GPU, driver, date and each
point's full settings). Progress goes to stderr. scripts/plot_bench.py DIR/results.csv draws the plots.

options:
  -o DIR              output directory (default bench-out)
  --append FILE       also append one JSON line per point to FILE (created if missing): the commit this binary
                      was built from, the date, the sweep, the GPU and driver, the scene, size and swept settings,
                      every pass's median / min / max ms, the total, memory, the metrics and the full settings
  --set KEY=VALUE     a setting for every point, after the sweep's own (repeatable; recorded in each line's
                      "set")
  --quiet             no progress lines

sweep file (docs/ACCURACY.md, "Benchmark sweeps"):
  {
    "name": "gi",                      label stored in results.json
    "warmup": 3, "frames": 16,         frames drawn before measuring, frames measured (defaults 3, 16)
    "warmup_ms": 500,                  the warm-up also lasts at least this many milliseconds (GPU clocks ramp up)
    "save_images": false,              also write DIR/images/<scene>_<W>x<H>_<point>.exr and .png
    "settle": true,                    let the bounce feedback converge before the warm-up (false: time the
                                       frames that converge it, as after a light or an object moved)
    "scenes": [{"path": "assets/cornell_box.gltf",   glTF path relative to the current directory, or "default"
                "camera": 0,                        the scene's camera (default 0; a framing camera if none)
                "reference": "refs/cornell_box.exr",            optional, relative to the sweep file
                "reference_one_bounce": "refs/cornell_box_1b.exr",  optional, likewise
                "environment": "sky.exr",                    optional: an environment map (as --environment),
                                                             relative to the current directory
                "add": [{"path": "Fox.glb", "translation": [0, 0, 0], "rotation_y": 90, "scale": 0.01}],
                                                             optional: other files' scenes placed into it
                                                             (translation, turn about +Y in degrees, scale)
                "animation": 1,
                "sky": true}],                               optional: the clear sky of the file's own sun as its
                                                             environment (as --sky)                            optional: the scene's animation N (an added scene's
                                                             come after the file's own) plays 1/60 s a frame
                                                             through the warm-up and the measured frames
    "resolutions": [[256, 256], [1920, 1080]],       [width, height] pairs (default [[1280, 720]])
    "base": {"voxel.resolution": 64},                settings applied to every point
    "grid": {"voxel.resolution": [64, 128], "cone.diffuseCones": ["4", "6"]},   cartesian product
    "points": [{}, {"cone.stepFactor": 0.25}]        explicit setting maps (one knob at a time)
  }
  Setting keys and values are those of `lucent render --print-settings` / --set; "preset": NAME applies a preset
  (fast, balanced, accurate) where it stands. The points are the grid's
  combinations (keys in alphabetical order, the first varying slowest), each with every entry of "points" applied
  on top (a missing grid is one empty combination, missing points one empty point). "{width}" and "{height}" in a reference path are replaced by the point's resolution;
  a reference whose size differs from a resolution it is used at is an error before anything renders.
)";

namespace {

fs::path referencePath(const Sweep& sweep, const std::string& pattern, int width, int height) {
  std::string path = pattern;
  const std::pair<std::string, int> tokens[] = {{"{width}", width}, {"{height}", height}};
  for (const auto& [token, value] : tokens)
    for (size_t at; (at = path.find(token)) != std::string::npos;)
      path.replace(at, token.size(), std::to_string(value));
  fs::path result(path);
  return result.is_absolute() ? result : sweep.file.parent_path() / result;
}

// Reads each distinct reference once and checks its size against the resolution it is used at.
const ImageRGBA32F* loadReference(std::map<std::string, ImageRGBA32F>& cache, const Sweep& sweep,
                                  const std::string& pattern, int width, int height) {
  if (pattern.empty()) return nullptr;
  fs::path path = referencePath(sweep, pattern, width, height);
  auto it = cache.find(path.string());
  if (it == cache.end()) {
    if (!fs::exists(path)) fail("{}: reference {} does not exist", sweep.file.string(), path.string());
    it = cache.emplace(path.string(), readExr(path)).first;
  }
  if (it->second.width != width || it->second.height != height)
    fail("{}: reference {} is {}x{} but is used at {}x{}", sweep.file.string(), path.string(), it->second.width,
         it->second.height, width, height);
  return &it->second;
}

uint64_t fnv1a64(const std::string& text) {
  uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ull;
  return hash;
}

std::string sanitize(const std::string& name) {
  std::string out;
  for (char c : name) {
    bool keep = std::isalnum(static_cast<unsigned char>(c));
    if (keep)
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '_')
      out += '_';
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

double quantile(std::vector<double> values, double q) {  // linear interpolation between order statistics
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  double at = q * static_cast<double>(values.size() - 1);
  size_t low = static_cast<size_t>(std::floor(at));
  size_t high = std::min(low + 1, values.size() - 1);
  return values[low] + (values[high] - values[low]) * (at - static_cast<double>(low));
}

struct PassTime {
  std::string name;
  double median = 0, min = 0, max = 0, p25 = 0, p75 = 0;
  size_t frames = 0;
};

struct Metrics {
  double flip = 0, hdrflip = 0, relmse = 0, smape = 0, bias = 0, psnr = 0, ssim = 0;
};

struct PointResult {
  std::string scene, scenePath;
  std::string environment;  // the sweep scene's environment map, as written; empty = none
  int width = 0, height = 0;
  size_t point = 0;
  std::string hash;
  json settings;
  std::vector<std::pair<std::string, std::string>> swept;  // key, effective value
  std::vector<PassTime> passes;
  double totalMs = 0;
  std::vector<MemoryEntry> memory;
  double memoryMiB = 0;
  std::optional<Metrics> metrics, metricsOneBounce;
};

Metrics measure(const ImageRGBA32F& image, const ImageRGBA32F& reference, const std::string& name,
                const std::string& referenceName) {
  ImageComparison c = compareImages(image, reference, name, referenceName);
  Metrics m;
  m.flip = c.ldrFlip.mean;
  m.hdrflip = c.hdrFlip ? c.hdrFlip->map.mean : 0.0;
  m.relmse = c.relMse;
  m.smape = c.smape;
  m.bias = c.bias;
  m.psnr = c.psnr;
  m.ssim = c.ssim;
  return m;
}

std::string number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  return fmt::format("{:.6g}", value);
}

json jsonNumber(double value) { return std::isfinite(value) ? json(value) : json(number(value)); }

std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// The columns: fixed ones, each swept key, total, the union of the passes seen (in order of first appearance),
// memory, then the metrics.
std::vector<std::string> passColumns(const std::vector<PointResult>& results) {
  std::vector<std::string> names;
  for (const PointResult& result : results)
    for (const PassTime& pass : result.passes)
      if (std::find(names.begin(), names.end(), pass.name) == names.end()) names.push_back(pass.name);
  return names;
}

void writeCsv(const fs::path& path, const Sweep& sweep, const std::vector<PointResult>& results) {
  std::vector<std::string> passes = passColumns(results);
  std::string out = "scene,width,height,point,settings_hash";
  for (const std::string& key : sweep.sweptKeys) out += fmt::format(",{}", csvField(key));
  out += ",total_ms";
  for (const std::string& pass : passes) out += fmt::format(",pass_{}_ms", sanitize(pass));
  out += ",memory_mib,flip,hdrflip,relmse,smape,bias,psnr,ssim,flip_1b,hdrflip_1b,relmse_1b\n";
  for (const PointResult& r : results) {
    out += fmt::format("{},{},{},{},{}", csvField(r.scene), r.width, r.height, r.point, r.hash);
    for (const auto& [key, value] : r.swept) out += fmt::format(",{}", csvField(value));
    out += fmt::format(",{}", number(r.totalMs));
    for (const std::string& pass : passes) {
      auto it = std::find_if(r.passes.begin(), r.passes.end(), [&](const PassTime& p) { return p.name == pass; });
      out += fmt::format(",{}", (it == r.passes.end() ? std::string() : number(it->median)));
    }
    out += fmt::format(",{}", number(r.memoryMiB));
    if (r.metrics)
      for (double v : {r.metrics->flip, r.metrics->hdrflip, r.metrics->relmse, r.metrics->smape, r.metrics->bias,
                       r.metrics->psnr, r.metrics->ssim})
        out += fmt::format(",{}", number(v));
    else
      out += ",,,,,,,";
    if (r.metricsOneBounce)
      for (double v : {r.metricsOneBounce->flip, r.metricsOneBounce->hdrflip, r.metricsOneBounce->relmse})
        out += fmt::format(",{}", number(v));
    else
      out += ",,,";
    out += "\n";
  }
  writeFile(path, out);
}

json metricsJson(const std::optional<Metrics>& m);

// One line of the results file: what docs/BENCHMARKS.md's tables are printed from (scripts/bench_tables.py).
std::string resultLine(const Sweep& sweep, const GlInfo& info, const std::string& date, const PointResult& r,
                       const std::vector<std::string>& extra) {
  json line;
  line["commit"] = buildCommit();
  line["date"] = date;
  line["sweep"] = sweep.name;
  line["sweep_file"] = sweep.file.string();
  line["card"] = info.renderer;
  line["driver"] = info.version;
  line["scene"] = r.scenePath;
  if (!r.environment.empty()) line["environment"] = r.environment;
  line["width"] = r.width;
  line["height"] = r.height;
  line["point"] = r.point;
  json swept = json::object();
  for (const auto& [key, value] : r.swept) swept[key] = value;
  line["swept"] = swept;
  json passes = json::object();
  for (const PassTime& p : r.passes)
    passes[p.name] = {{"median_ms", p.median}, {"min_ms", p.min}, {"max_ms", p.max}, {"frames", p.frames}};
  line["passes"] = passes;
  line["total_ms"] = r.totalMs;
  line["memory_mib"] = r.memoryMiB;
  json memory = json::object();
  for (const MemoryEntry& entry : r.memory) memory[entry.resource] = static_cast<double>(entry.bytes) / (1 << 20);
  line["memory"] = memory;
  line["metrics"] = metricsJson(r.metrics);
  line["metrics_one_bounce"] = metricsJson(r.metricsOneBounce);
  line["set"] = extra;
  line["settings_hash"] = r.hash;
  line["settings"] = r.settings;
  return line.dump() + "\n";
}

json metricsJson(const std::optional<Metrics>& m) {
  if (!m) return nullptr;
  return {{"flip", jsonNumber(m->flip)},   {"hdrflip", jsonNumber(m->hdrflip)}, {"relmse", jsonNumber(m->relmse)},
          {"smape", jsonNumber(m->smape)}, {"bias", jsonNumber(m->bias)},       {"psnr", jsonNumber(m->psnr)},
          {"ssim", jsonNumber(m->ssim)}};
}

void writeJson(const fs::path& path, const Sweep& sweep, const GlInfo& info, const std::string& platform,
               const std::string& date, const std::vector<PointResult>& results) {
  json document;
  document["name"] = sweep.name;
  document["commit"] = buildCommit();
  document["sweep"] = sweep.file.string();
  document["date"] = date;
  document["gpu"] = {{"renderer", info.renderer},
                     {"vendor", info.vendor},
                     {"version", info.version},
                     {"glsl", info.glsl},
                     {"platform", platform}};
  document["warmup"] = sweep.warmup;
  document["warmup_ms"] = sweep.warmupMs;
  document["settle"] = sweep.settle;
  document["frames"] = sweep.frames;
  document["swept_keys"] = sweep.sweptKeys;
  json points = json::array();
  for (const PointResult& r : results) {
    json point;
    point["scene"] = r.scene;
    point["scene_path"] = r.scenePath;
    if (!r.environment.empty()) point["environment"] = r.environment;
    point["width"] = r.width;
    point["height"] = r.height;
    point["point"] = r.point;
    point["settings_hash"] = r.hash;
    json swept = json::object();
    for (const auto& [key, value] : r.swept) swept[key] = value;
    point["swept"] = swept;
    point["total_ms"] = r.totalMs;
    json passes = json::array();
    for (const PassTime& p : r.passes)
      passes.push_back({{"name", p.name},
                        {"median_ms", p.median},
                        {"min_ms", p.min},
                        {"max_ms", p.max},
                        {"p25_ms", p.p25},
                        {"p75_ms", p.p75},
                        {"iqr_ms", p.p75 - p.p25},
                        {"frames", p.frames}});
    point["passes"] = passes;
    json memory = json::array();
    for (const MemoryEntry& entry : r.memory)
      memory.push_back({{"resource", entry.resource}, {"mib", static_cast<double>(entry.bytes) / (1 << 20)}});
    point["memory_mib"] = r.memoryMiB;
    point["memory"] = memory;
    point["metrics"] = metricsJson(r.metrics);
    point["metrics_one_bounce"] = metricsJson(r.metricsOneBounce);
    point["settings"] = r.settings;
    points.push_back(point);
  }
  document["points"] = points;
  writeFile(path, document.dump(2) + "\n");
}

std::string utcDate() {
  std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

std::string duration(double seconds) {
  int s = static_cast<int>(std::lround(seconds));
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60)
         : s >= 60 ? fmt::format("{}m{:02}s", s / 60, s % 60)
                   : fmt::format("{}s", s);
}

}  // namespace

int runBench(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kBenchHelp, stdout);
    return 0;
  }
  fs::path outDir = args.value("-o").value_or("bench-out");
  bool quiet = args.flag("--quiet");
  std::optional<std::string> append = args.value("--append");
  std::vector<std::string> extra = args.values("--set");
  std::vector<std::string> positional = args.positional();
  if (positional.size() != 1) throw UsageError{"expected one sweep file"};

  // Everything that can be wrong with the input fails here, before the first frame: the file, every point's
  // settings, every scene's path and every reference's existence and size.
  Sweep sweep = parseSweep(positional[0]);
  std::vector<Settings> settingsOfPoint;
  for (size_t i = 0; i < sweep.points.size(); ++i) settingsOfPoint.push_back(pointSettings(sweep, i, extra));
  for (const SweepScene& scene : sweep.scenes)
    for (const std::string& path : [&] {
           std::vector<std::string> paths{scene.path};
           for (const SweepAddition& a : scene.add) paths.push_back(a.path);
           return paths;
         }())
      if (path != "default" && !fs::exists(path)) fail("{}: scene {} does not exist", sweep.file.string(), path);
  std::map<std::string, ImageRGBA32F> references;
  for (const SweepScene& scene : sweep.scenes)
    for (auto [width, height] : sweep.resolutions) {
      loadReference(references, sweep, scene.reference, width, height);
      loadReference(references, sweep, scene.referenceOneBounce, width, height);
    }

  createFolder(outDir, outDir);
  if (sweep.saveImages) createFolder(outDir / "images", outDir / "images");
  HeadlessContext context;
  GlInfo info = queryGlInfo();
  std::string date = utcDate();
  size_t total = sweep.scenes.size() * sweep.resolutions.size() * sweep.points.size(), done = 0;
  auto start = std::chrono::steady_clock::now();
  std::vector<PointResult> results;
  if (!quiet)
    std::fprintf(stderr, "bench %s: %zu point(s) on %s | %s\n", sweep.name.c_str(), total, info.renderer.c_str(),
                 info.version.c_str());

  for (const SweepScene& sweepScene : sweep.scenes) {
    std::vector<std::string> file;
    if (sweepScene.path != "default") file.push_back(sweepScene.path);
    Scene scene = sceneFromArgs(
        file, sweepScene.environment.empty() ? std::nullopt : std::optional<std::string>(sweepScene.environment),
        sweepScene.sky);
    for (const SweepAddition& a : sweepScene.add) {
      GltfOptions options;
      options.defaultSun = false;  // lit by the scene it is placed in
      Scene added = loadGltf(a.path, options);
      glm::mat4 place = glm::translate(glm::mat4(1.0f), a.translation) *
                        glm::rotate(glm::mat4(1.0f), glm::radians(a.rotationY), glm::vec3(0, 1, 0)) *
                        glm::scale(glm::mat4(1.0f), glm::vec3(a.scale));
      addScene(scene, added, place);
      scene.name += "+" + added.name;
    }
    if (sweepScene.animation >= 0 && static_cast<size_t>(sweepScene.animation) >= scene.animations.size())
      fail("{}: scene {} has {} animation(s), not animation {}", sweep.file.string(), scene.name,
           scene.animations.size(), sweepScene.animation);
    for (auto [width, height] : sweep.resolutions) {
      const ImageRGBA32F* reference = loadReference(references, sweep, sweepScene.reference, width, height);
      const ImageRGBA32F* referenceOneBounce =
          loadReference(references, sweep, sweepScene.referenceOneBounce, width, height);
      CameraView view = sceneCamera(scene, sweepScene.camera, static_cast<float>(width) / static_cast<float>(height));
      for (size_t pointIndex = 0; pointIndex < sweep.points.size(); ++pointIndex) {
        const Settings& settings = settingsOfPoint[pointIndex];
        PointResult result;
        result.scene = scene.name;
        result.scenePath = sweepScene.path;
        result.environment = sweepScene.environment;
        result.width = width;
        result.height = height;
        result.point = pointIndex;
        std::string settingsJson = settingsToJson(settings);
        result.settings = json::parse(settingsJson);
        result.hash = fmt::format("{:016x}", fnv1a64(settingsJson));
        for (const std::string& key : sweep.sweptKeys) {
          size_t dot = key.find('.');
          if (dot == std::string::npos) {  // "preset": what the point names, else none
            std::string named = "-";
            for (const auto& [k, value] : sweep.points[pointIndex].assignments)
              if (k == key) named = settingValueText(value);
            result.swept.emplace_back(key, named);
            continue;
          }
          result.swept.emplace_back(key, settingValueText(result.settings[key.substr(0, dot)][key.substr(dot + 1)]));
        }

        // A fresh renderer per point: every setting then takes effect exactly as in `lucent render`. An animated
        // scene starts from its pose as loaded (a copy: the player writes its deformed meshes' vertices) and moves
        // on 1/60 s a frame from the warm-up's first frame.
        ImageRGBA32F image;
        {
          Scene animated;
          if (sweepScene.animation >= 0) animated = scene;
          const Scene& drawn = sweepScene.animation >= 0 ? animated : scene;
          Renderer renderer(drawn, settings);
          std::optional<AnimationPlayer> player;
          if (sweepScene.animation >= 0) {
            player.emplace(animated);
            player->select(sweepScene.animation);
          }
          const int frameWidth = width,
                    frameHeight = height;  // clang-tidy's clang 14 cannot capture structured bindings
          auto render = [&] {
            if (player) player->advance(1.0 / 60.0), player->apply(renderer);
            renderer.render(view, frameWidth, frameHeight);
          };
          // Warm up for `warmup` frames and at least `warmup_ms`: each point follows seconds of CPU work (loading,
          // metrics) during which the GPU idles and clocks down; the first sweep on an H100 measured the same pass
          // 0.6 to 3.2 ms apart between points with 3 frames of warm-up.
          // The bounce light converges first (voxel.feedback), as `lucent render` lets it; then the warm-up.
          if (sweep.settle) renderer.settle(view, width, height);
          auto warmStart = std::chrono::steady_clock::now();
          for (int frame = 0; frame < sweep.warmup ||
                              std::chrono::steady_clock::now() - warmStart < std::chrono::milliseconds(sweep.warmupMs);
               ++frame) {
            render();
            glFinish();
          }
          renderer.timers().finish();
          renderer.timers().clearSamples();
          for (int frame = 0; frame < sweep.frames; ++frame) render();
          renderer.timers().finish();
          checkGlError("bench");
          for (const std::string& pass : renderer.timers().passOrder()) {
            std::vector<double> samples = renderer.timers().samples(pass);
            // Without warm-up the first frame pays for first-use costs (as in lucent render): drop it.
            if (sweep.warmup == 0 && samples.size() > 1) samples.erase(samples.begin());
            // Ran only during warm-up (e.g. voxelization of a static scene), or its timer gave no figure
            // (GpuTimers::unavailable): nothing to record.
            if (samples.empty()) continue;
            PassTime time;
            time.name = pass;
            time.median = gl::median(samples);
            time.min = *std::min_element(samples.begin(), samples.end());
            time.max = *std::max_element(samples.begin(), samples.end());
            time.p25 = quantile(samples, 0.25);
            time.p75 = quantile(samples, 0.75);
            time.frames = samples.size();
            result.totalMs += time.median;
            result.passes.push_back(time);
          }
          result.memory = renderer.memory();
          for (const MemoryEntry& entry : result.memory)
            result.memoryMiB += static_cast<double>(entry.bytes) / (1 << 20);
          if (reference || referenceOneBounce || sweep.saveImages) image = renderer.readHdr();
          if (sweep.saveImages) {
            fs::path stem = outDir / "images" / fmt::format("{}_{}x{}_{}", scene.name, width, height, pointIndex);
            writeExr(stem.string() + ".exr", image);
            writePng(stem.string() + ".png", renderer.readLdr());
          }
        }
        std::string imageName = fmt::format("{} {}x{} point {}", scene.name, width, height, pointIndex);
        if (reference)
          result.metrics =
              measure(image, *reference, imageName, referencePath(sweep, sweepScene.reference, width, height).string());
        if (referenceOneBounce)
          result.metricsOneBounce =
              measure(image, *referenceOneBounce, imageName,
                      referencePath(sweep, sweepScene.referenceOneBounce, width, height).string());
        results.push_back(std::move(result));
        // Rewritten after every point, so an interrupted sweep keeps what it measured.
        writeCsv(outDir / "results.csv", sweep, results);
        writeJson(outDir / "results.json", sweep, info, context.platform(), date, results);
        if (append) appendFile(*append, resultLine(sweep, info, date, results.back(), extra));

        ++done;
        if (!quiet) {
          const PointResult& r = results.back();
          std::string knobs;
          for (const auto& [key, value] : sweep.points[pointIndex].assignments)
            knobs += " " + key + "=" + settingValueText(value);
          double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          double eta = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
          std::string error = r.metrics ? fmt::format(", hdrflip {:.4f}", r.metrics->hdrflip) : std::string();
          std::fprintf(stderr, "[%zu/%zu] %s %dx%d%s total %.3f ms%s, ETA %s\n", done, total, r.scene.c_str(), width,
                       height, knobs.c_str(), r.totalMs, error.c_str(), duration(eta).c_str());
        }
      }
    }
  }
  std::printf("wrote %s\nwrote %s\n", (outDir / "results.csv").string().c_str(),
              (outDir / "results.json").string().c_str());
  if (glErrorCount() > 0) {
    std::fprintf(stderr, "lucent: %llu OpenGL error(s) during the bench (first printed above)\n",
                 static_cast<unsigned long long>(glErrorCount()));
    return 1;
  }
  return 0;
}

}  // namespace lucent::app
