// lucent info: the GL device and the optional extensions Lucent uses on it.
#include <epoxy/gl.h>

#include <cstdio>

#include "cli.h"
#include "platform/gl_context.h"
#include "platform/gl_info.h"
#include "scene/image_io.h"

namespace lucent::app {

int runInfo(int argc, char** argv) {
  Args args(argc, argv, 2);
  if (args.flag("--help") || args.flag("-h")) {
    std::puts(
        "usage: lucent info\n\nCreates a headless OpenGL 4.5 core context (EGL device platform, else Mesa\n"
        "surfaceless) and prints vendor, renderer, version and the optional extensions Lucent will use.");
    return 0;
  }
  args.positional();  // rejects unknown options
  HeadlessContext context;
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
  return 0;
}

}  // namespace lucent::app
