// lucent reference: the CPU path-traced ground truth (engine/reference) of the frame `lucent render` draws, as a linear
// EXR, with a progress bar on the terminal.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>

#include "cli.h"
#include "core/error.h"
#include "core/file.h"
#include "reference/path_tracer.h"
#include "scene/image_io.h"

namespace lucent::app {

static const char* kReferenceHelp = R"(usage: lucent reference [SCENE] [OPTIONS]

Path traces SCENE (.gltf or .glb; the built-in Cornell box when omitted) on the CPU with the camera, lights and
materials `lucent render` uses, and writes the linear radiance as an EXR: the reference that real-time frames are
measured against. Unbiased: next-event estimation for punctual lights and emissive triangles, multiple importance
sampling with BSDF sampling, Russian roulette after 3 bounces. The same seed gives the same image for any --threads.

options:
  -o FILE              output .exr (default out/<scene>_reference.exr)
  --spp N              samples per pixel (default 64)
  --bounces B          indirect bounces (default -1: unlimited, ended by Russian roulette). Vertex 0 is the surface
                       the camera sees; counted are its emission and the direct light (emitters, lights,
                       background) at vertices 0..B: 0 = direct lighting only, 1 = direct plus one bounce of
                       indirect light (what a one-bounce cone tracer computes)
  --seed S             random seed (default 0)
  --width W            image width in pixels (default 1280)
  --height H           image height in pixels (default 720)
  --camera N           use the scene's N-th camera (default 0; a framing camera if the scene has none)
  --threads T          worker threads (default: every hardware thread)
  --environment FILE   an equirectangular HDR image (.exr, .hdr): the light of rays that leave the scene (as
                       `lucent render --environment`; instead of render.background)
  --sky                the clear sky of the file's own sun (its first directional light) as the environment:
                       Preetham's daylight model, as the default sun's sky (docs/GLTF.md)
  --time T             pose the scene at T seconds of its animation, as `lucent render --time` does
  --animation N        which animation --time poses (default 0)
  --settings FILE      settings JSON; only render.background (radiance of escaping rays) is used
  --set KEY=VALUE      change one setting, e.g. --set render.background=[0.1,0.1,0.1] (repeatable)
  --quiet              print only the output path
)";

namespace {

std::string formatSeconds(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  if (seconds < 60) return fmt::format("{:.1f}s", seconds);
  int total = static_cast<int>(seconds + 0.5);
  if (total < 3600) return fmt::format("{}m{:02}s", total / 60, total % 60);
  return fmt::format("{}h{:02}m", total / 3600, (total / 60) % 60);
}

// A bar redrawn in place on a terminal; elsewhere (logs, CI) a line at every 10%.
struct Progress {
  bool terminal = isatty(fileno(stderr)) != 0;
  int lastDecile = 0;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

  void operator()(int done, int total) {
    double fraction = total > 0 ? static_cast<double>(done) / total : 1.0;
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : -1.0;
    if (terminal) {
      constexpr int width = 40;
      int filled = static_cast<int>(fraction * width);
      std::string bar(static_cast<size_t>(filled), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\rreference [%s] %3d%%  %s elapsed, ETA %s   ", bar.c_str(),
                   static_cast<int>(fraction * 100), formatSeconds(elapsed).c_str(), formatSeconds(eta).c_str());
      if (done >= total) std::fputc('\n', stderr);
      std::fflush(stderr);
    } else {
      int decile = static_cast<int>(fraction * 10);
      if (decile > lastDecile) {
        lastDecile = decile;
        std::fprintf(stderr, "reference: %3d%%, %s elapsed, ETA %s\n", decile * 10, formatSeconds(elapsed).c_str(),
                     formatSeconds(eta).c_str());
      }
    }
  }
};

}  // namespace

int runReference(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kReferenceHelp, stdout);
    return 0;
  }
  Settings settings = settingsFromArgs(args);
  ReferenceOptions options;
  auto output = args.value("-o");
  options.width = args.intValue("--width", 1, 16384).value_or(1280);
  options.height = args.intValue("--height", 1, 16384).value_or(720);
  options.samplesPerPixel = args.intValue("--spp", 1, 1 << 24).value_or(64);
  options.bounces = args.intValue("--bounces", -1, 1000).value_or(-1);
  options.seed = static_cast<uint64_t>(args.intValue("--seed", 0, 2147483647).value_or(0));
  options.threads = args.intValue("--threads", 1, 4096).value_or(0);
  int camera = args.intValue("--camera", 0, 1 << 20).value_or(-1);
  bool quiet = args.flag("--quiet");
  std::optional<std::string> environment = args.value("--environment");
  bool sky = args.flag("--sky");
  PoseArgs pose = poseFromArgs(args);
  std::vector<std::string> positional = args.positional();
  if (output && std::filesystem::path(*output).extension() != ".exr") throw UsageError{"-o must name an .exr file"};
  options.background = settings.render.background;

  Scene scene = sceneFromArgs(positional, environment, sky);
  applyPose(pose, scene);
  std::filesystem::path path =
      output ? std::filesystem::path(*output) : std::filesystem::path("out") / (scene.name + "_reference.exr");
  CameraView view = sceneCamera(scene, camera, static_cast<float>(options.width) / static_cast<float>(options.height));
  PathTracer tracer(scene, options.threads);
  Progress progress;
  if (!quiet) options.progress = std::ref(progress);
  ReferenceResult result = tracer.render(view, options);

  // The EXR holds half floats: larger values would become infinities, so they saturate at the largest half.
  constexpr float kHalfMax = 65504.0f;
  size_t saturated = 0;
  for (float& value : result.image.pixels)
    if (value > kHalfMax) value = kHalfMax, ++saturated;
  createParentFolder(path);
  writeExr(path, result.image);

  if (!quiet) {
    std::printf("scene     %s (%zu triangles, %zu emissive, %zu punctual lights)\n", scene.source.c_str(),
                tracer.triangleCount(), tracer.emissiveTriangleCount(), scene.lightNodes.size());
    std::printf("image     %dx%d, %d samples per pixel, bounces %s, seed %llu\n", options.width, options.height,
                options.samplesPerPixel, options.bounces < 0 ? "unlimited" : std::to_string(options.bounces).c_str(),
                static_cast<unsigned long long>(options.seed));
    double seconds = std::max(result.seconds, 1e-9);
    std::printf("time      %.2f s: %.3f M samples/s, %.2f M rays/s\n", result.seconds,
                static_cast<double>(result.samples) / seconds * 1e-6,
                static_cast<double>(result.rays) / seconds * 1e-6);
    std::printf("discarded %llu NaN/Inf sample(s) of %llu\n", static_cast<unsigned long long>(result.discardedSamples),
                static_cast<unsigned long long>(result.samples));
    if (saturated > 0)
      std::printf("saturated %zu channel value(s) above %.0f (the EXR's half-float limit)\n", saturated,
                  static_cast<double>(kHalfMax));
  }
  std::printf("wrote %s\n", path.string().c_str());
  return 0;
}

}  // namespace lucent::app
