// The README's main job: `lucent render` with no scene writes out/cornell_box.png and out/cornell_box.exr and
// prints per-pass GPU times and GPU memory.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>

#include "core/file.h"
#include "gpu_test.h"

namespace lucent {
namespace {

TEST(RenderCommand, DefaultSceneWritesPngAndExrAndReportsTimesAndMemory) {
  auto dir = test::outputDir("render_cli");
  std::filesystem::remove_all(dir / "out");
  std::string command = "cd " + dir.string() + " && " + LUCENT_EXECUTABLE +
                        " render --width 96 --height 64 --frames 3 > stdout.txt 2> stderr.txt";
  int status = std::system(command.c_str());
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
}

}  // namespace
}  // namespace lucent
