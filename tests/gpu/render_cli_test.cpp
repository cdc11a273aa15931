// The README's main job: `lucent render` with no scene writes out/cornell_box.png and out/cornell_box.exr and
// prints per-pass GPU times and GPU memory.
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "core/file.h"
#include "gpu_test.h"

namespace lucent {
namespace {

TEST(RenderCommand, DefaultSceneWritesPngAndExrAndReportsTimesAndMemory) {
  auto dir = test::outputDir("render_cli");
  std::filesystem::remove_all(dir / "out");
  std::string command = "cd " + dir.string() + " && " + LUCENT_COMMAND +
                        " render --width 96 --height 64 --frames 3 > stdout.txt 2> stderr.txt";
  auto start = std::chrono::steady_clock::now();
  int status = std::system(command.c_str());
  double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << readFile(dir / "stderr.txt");
  ImageRGBA8 png = readPng(dir / "out/cornell_box.png");
  ImageRGBA32F exr = readExr(dir / "out/cornell_box.exr");
  EXPECT_EQ(png.width, 96);
  EXPECT_EQ(png.height, 64);
  EXPECT_EQ(exr.width, 96);
  EXPECT_EQ(exr.height, 64);
  // The emissive panel (radiance 8) is visible: the EXR is HDR, not clipped to 1.
  EXPECT_GT(*std::max_element(exr.pixels.begin(), exr.pixels.end()), 4.0f);
  std::string out = readFile(dir / "stdout.txt");
  for (const char* expected : {"g-buffer", "deferred lighting", "tone map", "shadow maps", "GPU memory",
                               "wrote out/cornell_box.png", "wrote out/cornell_box.exr"})
    EXPECT_NE(out.find(expected), std::string::npos) << expected << " missing from:\n" << out;
  // No pass took longer than the whole process: a timer that says so (llvmpipe's first query returns the time
  // since boot) is reported as unavailable, not as a figure.
  std::istringstream lines(
      out.substr(out.find("GPU time per pass"), out.find("sum of medians") - out.find("GPU time per pass")));
  std::string line;
  std::getline(lines, line);
  int passes = 0;
  while (std::getline(lines, line)) {
    if (line.size() < 24 || line.find("unavailable") != std::string::npos) continue;
    std::istringstream fields(line.substr(23));
    double median = 0, min = 0, max = 0;
    ASSERT_TRUE(fields >> median >> min >> max) << line;
    EXPECT_LE(max, wallMs) << line;
    ++passes;
  }
  EXPECT_GT(passes, 5);
}

}  // namespace
}  // namespace lucent
