// lucent render: headless rendering to PNG (tone-mapped) and EXR (linear HDR), with per-pass GPU times and memory.
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "cli.h"
#include "core/error.h"
#include "core/file.h"
#include "gl/debug.h"
#include "passes/lighting.h"
#include "platform/gl_context.h"
#include "platform/gl_info.h"
#include "render/renderer.h"
#include "scene/image_io.h"
#include "voxel/voxel_volume.h"

namespace lucent::app {

static const char* kRenderHelp = R"(usage: lucent render [SCENE] [OPTIONS]

Renders SCENE (.gltf or .glb; the built-in Cornell box when omitted) offscreen through EGL and writes
out/<scene>.png (tone-mapped sRGB) and out/<scene>.exr (linear HDR radiance), then prints per-pass GPU
times (medians over the frames drawn) and GPU memory per resource.

options:
  -o FILE              write only FILE (.png or .exr) instead of both default outputs
  --width W            image width in pixels (default 1280)
  --height H           image height in pixels (default 720)
  --camera N           use the scene's N-th camera (default 0; a framing camera if the scene has none)
  --frames N           frames to draw (default: render.frames); times are medians over them
  --environment FILE   an equirectangular HDR image (.exr, .hdr) of the light around the scene: the background and
                       what rays and cones leaving the scene see (instead of render.background)
  --sky                the clear sky of the file's own sun (its first directional light) as the environment:
                       Preetham's daylight model, as the default sun's sky (docs/GLTF.md)
  --time T             pose the scene at T seconds of its animation (glTF animations: node translation, rotation,
                       scale; before the first key the first pose, after the last the last); default: as the file
                       places its nodes
  --animation N        which animation --time poses (default 0)
  --preset NAME        fast, balanced (the defaults) or accurate: GI's speed/accuracy points (docs/ACCURACY.md)
  --settings FILE      settings JSON (the same keys as --set and the viewer's panel; "preset": NAME allowed)
  --set KEY=VALUE      change one setting, e.g. --set tonemap.exposure=1.5 (repeatable)
  --print-settings     print every setting as JSON, with its current value, and exit
  --print-graph        after rendering, print the last frame's passes: what each read and wrote, whether it ran
  --quiet              print only the output paths
)";

int runRender(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::fputs(kRenderHelp, stdout);
    return 0;
  }
  Settings settings = settingsFromArgs(args);
  if (args.flag("--print-settings")) {
    std::fputs(settingsToJson(settings).c_str(), stdout);
    return 0;
  }
  auto output = args.value("-o");
  int width = args.intValue("--width", 1, 16384).value_or(1280);
  int height = args.intValue("--height", 1, 16384).value_or(720);
  int camera = args.intValue("--camera", 0, 1 << 20).value_or(-1);
  if (auto frames = args.intValue("--frames", 1, 10000)) settings.render.frames = *frames;
  bool quiet = args.flag("--quiet");
  bool printGraph = args.flag("--print-graph");
  std::optional<std::string> environment = args.value("--environment");
  bool sky = args.flag("--sky");
  PoseArgs pose = poseFromArgs(args);
  std::vector<std::string> positional = args.positional();
  if (output) {
    std::string extension = std::filesystem::path(*output).extension().string();
    if (extension != ".png" && extension != ".exr") throw UsageError{"-o must name a .png or .exr file"};
  }

  // Before the render, so that a path that cannot be written to fails at once.
  if (output)
    createParentFolder(*output);
  else
    createFolder("out", "out");

  Scene scene = sceneFromArgs(positional, environment, sky);
  applyPose(pose, scene);
  HeadlessContext context;
  Renderer renderer(scene, settings);
  CameraView view = sceneCamera(scene, camera, static_cast<float>(width) / static_cast<float>(height));
  // With voxel.feedback the light in the volume converges over frames: draw until it has, then the frames asked for.
  int settleFrames = renderer.settle(view, width, height);
  for (int frame = 0; frame < settings.render.frames; ++frame) renderer.render(view, width, height);
  renderer.timers().finish();
  checkGlError("render");

  std::vector<std::filesystem::path> written;
  auto writeOutput = [&](const std::filesystem::path& path) {
    if (path.extension() == ".exr")
      writeExr(path, renderer.readHdr());
    else
      writePng(path, renderer.readLdr());
    written.push_back(path);
  };
  if (output) {
    writeOutput(*output);
  } else {
    writeOutput(std::filesystem::path("out") / (scene.name + ".png"));
    writeOutput(std::filesystem::path("out") / (scene.name + ".exr"));
  }

  if (!quiet) {
    GlInfo info = queryGlInfo();
    std::printf("scene     %s (%zu triangles, %zu materials, %zu lights + %d random, %zu cameras)\n",
                scene.source.c_str(), scene.triangleCount(), scene.materials.size(), scene.lightNodes.size(),
                settings.lights.randomCount, scene.cameraNodes.size());
    std::printf("device    %s | %s | %s (%s)\n", info.renderer.c_str(), info.vendor.c_str(), info.version.c_str(),
                context.platform().c_str());
    std::printf("image     %dx%d, %d frame(s)", width, height, settings.render.frames);
    if (settleFrames > 0 && settings.voxel.feedback && renderer.voxels())
      std::printf(" after %d for the bounce light to converge (last sweep changed it by %.2g)", settleFrames,
                  renderer.voxels()->lastSweepChange);
    std::printf("\n\n");
    std::printf("GPU time per pass (ms; median, min, max over the frames it ran in, after the first)\n");
    // A steady frame is the passes that ran in every frame; passes that ran in fewer (shadow maps or voxelization
    // of a static scene: the first frame only, with the driver's first-use costs) are summed apart.
    size_t most = 0;
    for (const std::string& pass : renderer.timers().passOrder())
      most = std::max(most, renderer.timers().samples(pass).size());
    double total = 0, fewer = 0;
    for (const std::string& pass : renderer.timers().passOrder()) {
      std::vector<double> samples = renderer.timers().samples(pass);
      if (samples.empty()) {
        std::printf("  %-20s unavailable (the driver's timer returned more than the wall-clock time)\n", pass.c_str());
        continue;
      }
      bool everyFrame = samples.size() == most;
      // The first frame pays for first-use costs (driver shader compilation, uploads): drop it when there are more.
      if (samples.size() > 1) samples.erase(samples.begin());
      double median = gl::median(samples);
      (everyFrame ? total : fewer) += median;
      std::printf("  %-20s %9.3f %9.3f %9.3f   (%zu frame(s))\n", pass.c_str(), median,
                  *std::min_element(samples.begin(), samples.end()), *std::max_element(samples.begin(), samples.end()),
                  samples.size());
    }
    std::printf("  %-20s %9.3f   (passes that ran in every frame)\n", "sum of medians", total);
    if (fewer > 0) std::printf("  %-20s %9.3f   (passes that ran in fewer frames)\n", "and the others", fewer);
    std::printf("\n");
    gpu::LightCullStats stats = renderer.lightCullStats();
    const LightSettings& l = settings.lights;
    bool forward = settings.render.shading == ShadingPath::forward;
    if (l.culling == LightCulling::tiled && !forward && !renderer.lightingPass().tiledLastFrame()) {
      std::printf("tiled culling skipped: no light has a finite range, every pixel shades every light\n\n");
    } else if (l.culling == LightCulling::tiled && !forward) {
      std::printf(
          "tiled culling (%dpx tiles, %d lights per round): %u tiles with surfaces, %u needed more than one "
          "round, largest list %u, %u list entries\n\n",
          l.tileSize, l.tileCapacity, stats.counters.w, stats.counters.x, stats.counters.z, stats.counters.y);
    } else if (l.culling != LightCulling::bruteForce) {
      bool clustered = l.culling == LightCulling::clustered;
      std::printf(
          "light grid (%s, %s assignment): %u cells take lights, largest list %u, %u list entries wanted, "
          "%u cells did not fit the pool and shaded with every light\n\n",
          clustered ? fmt::format("{}px clusters x {} slices", l.clusterTileSize, l.clusterSlices).c_str()
                    : fmt::format("{}px tiles", l.tileSize).c_str(),
          l.assignment == LightAssignment::binned ? "binned" : "brute-force", stats.counters.w, stats.counters.z,
          stats.counters.y, stats.counters.x);
    }
    if (glm::uvec4 raster = renderer.rasterCounts(); raster != glm::uvec4(0)) {
      // Summed over the two passes (each lists the same triangles).
      std::printf(
          "compute rasterizer: %u large triangles listed with %u tiles, %u did not fit the lists and drew "
          "themselves\n\n",
          raster.x / 2, raster.y / 2, raster.z / 2);
    }
    if (VoxelVolume* voxels = renderer.voxels()) {
      gpu::VoxelStats v{};
      glGetNamedBufferSubData(voxels->stats.get(), 0, sizeof(v), &v);
      std::printf(
          "voxel stats: %u fragment writes dropped (compare-and-swap retries exhausted), %u scatter texels hit "
          "a voxel",
          v.counters.x, v.counters.z);
      if (v.counters.y != 0) std::printf(", %u voxel writes found no brick", v.counters.y);
      if (v.counters.w != 0) std::printf(", instrumentation w %u", v.counters.w);
      std::printf("\n\n");
    }
    std::printf("GPU memory (MiB)\n");
    size_t sum = 0;
    for (const MemoryEntry& entry : renderer.memory()) {
      std::printf("  %-34s %10.3f\n", entry.resource.c_str(), static_cast<double>(entry.bytes) / (1 << 20));
      sum += entry.bytes;
    }
    std::printf("  %-34s %10.3f\n", "total allocated by Lucent", static_cast<double>(sum) / (1 << 20));
    if (long long used = driverMemoryUsedMiB(); used >= 0)
      std::printf("  %-34s %10lld\n", "driver: in use on the GPU", used);
    std::printf("\n");
  }
  if (printGraph) std::printf("%s\n", renderer.describeGraph().c_str());
  for (const auto& path : written) std::printf("wrote %s\n", path.string().c_str());
  if (glErrorCount() > 0) {
    std::fprintf(stderr, "lucent: %llu OpenGL error(s) during the render (first printed above)\n",
                 static_cast<unsigned long long>(glErrorCount()));
    return 1;
  }
  return 0;
}

}  // namespace lucent::app
