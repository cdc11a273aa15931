// lucent info: the GL device and the optional extensions Lucent uses on it; given a scene, what its voxel volume
// would allocate in each storage.
#include <epoxy/gl.h>

#include <fmt/format.h>

#include <cstdio>
#include <optional>

#include "cli.h"
#include "platform/gl_context.h"
#include "platform/gl_info.h"
#include "render/gpu_scene.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "voxel/voxel_volume.h"

namespace lucent::app {

namespace {

double mib(size_t bytes) { return static_cast<double>(bytes) / (1 << 20); }

// What the voxel volumes take dense and in bricks, from the brick maps the renderer would build (voxel/bricks.h):
// the full-resolution volumes (albedo, normal, emission when the scene emits, visibility with scatter injection,
// radiance, the bounce light with feedback) and the directional volumes' level 0 follow the bricks; their levels
// above and the filtered radiance copy of a mip filter stay dense.
void printVoxelStorage(const Scene& scene, Settings settings) {
  settings.voxel.storage = VoxelStorage::bricks;
  GpuScene gpu(scene);
  VoxelVolume v = createVoxelVolume(scene, settings);
  updateVoxelBricks(v, gpu, settings);
  const VoxelSettings& s = settings.voxel;
  size_t perVoxel = 4 + 4 + (v.hasEmission ? 4 : 0) + (s.injection == InjectionMethod::shadowMapScatter ? 4 : 0) + 8 +
                    (s.feedback ? 4 : 0);
  size_t voxels = static_cast<size_t>(v.resolution) * v.resolution * v.resolution;
  size_t brickVoxels = LUCENT_BRICK_SIZE * LUCENT_BRICK_SIZE * LUCENT_BRICK_SIZE;
  size_t fullDense = voxels * perVoxel;
  size_t fullBricks = static_cast<size_t>(v.bricks.capacity()) * brickVoxels * perVoxel + v.bricks.brickCount() * 4;
  int half = v.resolution / 2;
  size_t directionalDense = 6 * gl::storageBytes({GL_TEXTURE_3D, GL_RGBA16F, half, half, half, v.directionalLevels});
  const BrickMap& d = v.directionalBricks;
  size_t cell = LUCENT_DIRECTIONAL_CELL * LUCENT_DIRECTIONAL_CELL * LUCENT_DIRECTIONAL_CELL;
  size_t directionalBricks =
      6 * static_cast<size_t>(d.capacity()) * cell * 8 + d.brickCount() * 4 +
      6 * gl::storageBytes({GL_TEXTURE_3D, GL_RGBA16F, half / 2, half / 2, half / 2, v.directionalLevels - 1});
  size_t filtered = s.mipFilter != MipFilter::none ? voxels * 8 : 0;
  std::printf("\nscene      %s: %zu triangles\n", scene.source.c_str(), scene.triangleCount());
  std::printf("voxels     %d^3 of %.4g m (a side of %.4g m)\n", v.resolution, static_cast<double>(v.voxelSize),
              static_cast<double>(v.size));
  std::printf(
      "voxel memory (MiB: the %zu B a voxel of the full-resolution volumes take, + the directional mipmaps%s)\n",
      perVoxel, filtered ? " + the filtered copy" : "");
  std::printf("  dense    %10.3f = %.3f + %.3f%s\n", mib(fullDense + directionalDense + filtered), mib(fullDense),
              mib(directionalDense), filtered ? fmt::format(" + {:.3f}", mib(filtered)).c_str() : "");
  std::printf("  bricks   %10.3f = %.3f + %.3f%s\n", mib(fullBricks + directionalBricks + filtered), mib(fullBricks),
              mib(directionalBricks), filtered ? fmt::format(" + {:.3f}", mib(filtered)).c_str() : "");
  std::printf(
      "  bricks of %d^3 voxels occupied: %u of %zu (%.1f %%); of the directional level 0's, %d^3 voxels: %u of "
      "%zu (%.1f %%)\n",
      LUCENT_BRICK_SIZE, v.bricks.count, v.bricks.brickCount(),
      100.0 * v.bricks.count / static_cast<double>(v.bricks.brickCount()), 2 * LUCENT_DIRECTIONAL_BRICK, d.count,
      d.brickCount(), 100.0 * d.count / static_cast<double>(d.brickCount()));
}

}  // namespace

int runInfo(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::puts(
        "usage: lucent info [SCENE.gltf|.glb] [--preset NAME] [--settings FILE] [--set KEY=VALUE]...\n\n"
        "Creates a headless OpenGL 4.5 core context (EGL device platform, else Mesa\n"
        "surfaceless) and prints vendor, renderer, version and the optional extensions Lucent will use.\n"
        "With a scene: its voxel volume at these settings and what the voxel volumes take in each\n"
        "voxel.storage (dense; bricks: the bricks its geometry occupies).");
    return 0;
  }
  Settings settings = settingsFromArgs(args);
  std::vector<std::string> scenes = args.positional();  // rejects unknown options
  if (scenes.size() > 1) throw UsageError{"expected at most one scene file"};
  HeadlessContext context;
  std::optional<Scene> scene;  // loaded first: a file that does not load is the one line, before anything else
  if (!scenes.empty()) scene = loadGltf(scenes[0]);
  GlInfo info = queryGlInfo();
  std::printf("commit     %s\n", buildCommit());
  std::printf("platform   %s\nvendor     %s\nrenderer   %s\nversion    %s\nGLSL       %s\nimage I/O  %s\n",
              context.platform().c_str(), info.vendor.c_str(), info.renderer.c_str(), info.version.c_str(),
              info.glsl.c_str(), imageBackendName());
  if (!context.attempts().empty()) std::printf("EGL tried  %s\n", context.attempts().c_str());
  if (info.dedicatedMemoryMiB >= 0)
    std::printf("memory     %lld MiB dedicated, %lld MiB available\n", info.dedicatedMemoryMiB,
                info.availableMemoryMiB);
  // The limits the frame graph checks each resource against before allocating it (render/frame_graph.cpp).
  GLint texture2D = 0, texture3D = 0, layers = 0, samples = 0;
  GLint64 storage = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture2D);
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &texture3D);
  glGetIntegerv(GL_MAX_ARRAY_TEXTURE_LAYERS, &layers);
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &storage);
  std::printf("limits     textures %d (3D %d, %d layers, %d samples), storage buffers %lld MiB\n", texture2D, texture3D,
              layers, samples, static_cast<long long>(storage >> 20));
  std::printf("\noptional extensions ([used]: present and used; [ -- ]: present, not used by this build yet):\n");
  for (const OptionalFeature& feature : info.features)
    std::printf("  [%s] %-34s %s\n",
                !feature.present  ? "    "
                : feature.usedNow ? "used"
                                  : " -- ",
                feature.extension.c_str(), feature.use.c_str());
  if (scene) printVoxelStorage(*scene, settings);
  return 0;
}

}  // namespace lucent::app
