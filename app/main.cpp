// lucent: real-time global illumination renderer. Subcommands: render, view, info, compare, reference, bench.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli.h"
#include "core/error.h"

namespace {

const char* kUsage = R"(usage: lucent COMMAND [OPTIONS]

commands:
  render [SCENE]   render a glTF scene (default: the built-in Cornell box) offscreen to PNG and EXR
  view [SCENE]     open a window on the scene
  info             print the OpenGL device and the optional extensions Lucent will use
  reference [SCENE]  path trace the scene on the CPU (unbiased ground truth) to a linear EXR
  compare TEST REF image error metrics (FLIP, HDR-FLIP, relMSE, SMAPE, bias, PSNR, SSIM) and a heat map
  bench SWEEP.json run a settings sweep: per-pass GPU times, memory and error vs a reference, to CSV and JSON

`lucent COMMAND --help` describes each command's options.
)";

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") || !std::strcmp(argv[1], "help")) {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? 2 : 0;
  }
  std::string command = argv[1];
  try {
    if (command == "render") return lucent::app::runRender(argc, argv);
    if (command == "info") return lucent::app::runInfo(argc, argv);
    if (command == "view") return lucent::app::runView(argc, argv);
    if (command == "reference") return lucent::app::runReference(argc, argv);
    if (command == "compare") return lucent::app::runCompare(argc, argv);
    if (command == "bench") return lucent::app::runBench(argc, argv);
    std::fprintf(stderr, "lucent: unknown command '%s' (try lucent --help)\n", command.c_str());
    return 2;
  } catch (const lucent::app::UsageError& error) {
    std::fprintf(stderr, "lucent %s: %s (try lucent %s --help)\n", command.c_str(), error.message.c_str(),
                 command.c_str());
    return 2;
  } catch (const lucent::Error& error) {
    std::fprintf(stderr, "lucent: %s\n", error.what());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "lucent: internal error: %s\n", error.what());
    return 1;
  }
}
