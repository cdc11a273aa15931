// lucent info: the GL device and the optional extensions Lucent uses on it.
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
