// The real viewer under Xvfb (Mesa llvmpipe through GLX): its screenshot shows the panel, and outside the panel it
// equals `lucent render` of the same settings; settings saved from the viewer reproduce its image headless; a
// malformed scene dropped on the window keeps the previous scene and shows the error.
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/file.h"
#include "gpu_test.h"

namespace lucent {
namespace {

constexpr int kWidth = 640, kHeight = 360;

int shell(const std::string& command) {
  int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs the viewer for `frames` frames with `arguments`; returns its stdout.
std::string runViewer(const std::filesystem::path& dir, const std::string& arguments, int frames = 4) {
  // Under the asan preset, LeakSanitizer reports two 56-byte blocks allocated by Mesa's GLX driver, which is unloaded
  // before the leak check (frames "<unknown module>", so no suppression can name them): leak detection is off for
  // the viewer process only. (Without sanitizers the variable does nothing.)
  std::string command = "cd " + dir.string() +
                        " && ASAN_OPTIONS=detect_leaks=0 xvfb-run -a -s '-screen 0 1280x720x24' " + LUCENT_EXECUTABLE +
                        " view --no-vsync --width " + std::to_string(kWidth) + " --height " + std::to_string(kHeight) +
                        " --frames " + std::to_string(frames) + " " + arguments + " > viewer.out 2> viewer.err";
  EXPECT_EQ(shell(command), 0) << readFile(dir / "viewer.err");
  return readFile(dir / "viewer.out");
}

ImageRGBA8 renderHeadless(const std::filesystem::path& dir, const std::string& arguments) {
  std::string command = "cd " + dir.string() + " && " + LUCENT_COMMAND + " render --quiet --width " +
                        std::to_string(kWidth) + " --height " + std::to_string(kHeight) + " " + arguments +
                        " -o headless.png > /dev/null 2> render.err";
  EXPECT_EQ(shell(command), 0) << readFile(dir / "render.err");
  return readPng(dir / "headless.png");
}

struct Comparison {
  int maxOutside = 0;     // largest channel difference right of the panel
  double meanInside = 0;  // mean channel difference inside the panel
};

Comparison compare(const ImageRGBA8& shot, const ImageRGBA8& reference, int panelRight) {
  Comparison c;
  double inside = 0;
  size_t insideCount = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < shot.width; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        size_t i = (static_cast<size_t>(y) * shot.width + x) * 4 + ch;
        int d = std::abs(int(shot.pixels[i]) - int(reference.pixels[i]));
        if (x >= panelRight)
          c.maxOutside = std::max(c.maxOutside, d);
        else
          inside += d, ++insideCount;
      }
  c.meanInside = insideCount ? inside / static_cast<double>(insideCount) : 0;
  return c;
}

int panelRight(const std::filesystem::path& screenshot) {
  nlohmann::json info = nlohmann::json::parse(readFile(screenshot.string() + ".json"));
  EXPECT_TRUE(info["panelVisible"].get<bool>());
  return static_cast<int>(std::ceil(info["panel"][0].get<double>() + info["panel"][2].get<double>()));
}

// The viewer and `lucent render` run the same renderer on the same llvmpipe, through GLX and EGL: measured
// difference outside the panel 1 step (of 255), the last bit of the sRGB encode. 2 allows for that; anything
// else (a different camera, exposure or setting) moves many pixels by far more.
constexpr int kTolerance = 2;

TEST(Viewer, ScreenshotShowsPanelAndMatchesHeadlessRenderOutsideIt) {
  auto dir = test::outputDir("viewer_match");
  runViewer(dir, "--set voxel.resolution=32 --screenshot shot.png");
  ImageRGBA8 shot = readPng(dir / "shot.png");
  ASSERT_EQ(shot.width, kWidth);
  ASSERT_EQ(shot.height, kHeight);
  ImageRGBA8 reference = renderHeadless(dir, "--set voxel.resolution=32");
  int right = panelRight(dir / "shot.png");
  EXPECT_GT(right, 100);
  EXPECT_LT(right, kWidth - 100);
  Comparison c = compare(shot, reference, right);
  EXPECT_LE(c.maxOutside, kTolerance) << "the scene right of the panel differs from the headless render";
  EXPECT_GT(c.meanInside, 10.0) << "no panel drawn over the scene";
  // The scene is drawn (not a cleared window): the emissive panel of the Cornell box is near white.
  int bright = 0;
  for (size_t i = 0; i < shot.pixels.size(); i += 4) bright += shot.pixels[i] > 240 && shot.pixels[i + 1] > 240;
  EXPECT_GT(bright, 50);
}

TEST(Viewer, SettingsSavedFromTheViewerReproduceItsImage) {
  auto dir = test::outputDir("viewer_settings");
  std::ofstream(dir / "script.txt") << "0 set voxel.resolution=32\n"
                                       "0 set tonemap.exposure=1.25\n"
                                       "0 set tonemap.operator=aces\n"
                                       "0 set cone.diffuseCones=4\n"
                                       "1 save-settings saved.json\n";
  runViewer(dir, "--script script.txt --screenshot shot.png");
  ImageRGBA8 shot = readPng(dir / "shot.png");
  ImageRGBA8 reference = renderHeadless(dir, "--settings saved.json");
  ImageRGBA8 defaults = renderHeadless(dir, "--set voxel.resolution=32");
  int right = panelRight(dir / "shot.png");
  EXPECT_LE(compare(shot, reference, right).maxOutside, kTolerance);
  EXPECT_GT(compare(shot, defaults, right).maxOutside, 20) << "the script's settings changed nothing visible";
}

// The viewer's playback paused at a time (script `time`) shows what `lucent render --time` renders, and not the
// rest pose. Fixed bounces: the feedback settles from different starting light in the two (animation_test.cpp).
TEST(Viewer, PausedPlaybackShowsWhatRenderTimeRenders) {
  auto dir = test::outputDir("viewer_animation");
  test::writeAnimatedCornellBox(dir);
  std::ofstream(dir / "script.txt") << "0 time 1.5\n";
  std::string settings = "--set voxel.resolution=32 --set voxel.feedback=false";
  runViewer(dir, "animated.gltf " + settings + " --script script.txt --screenshot shot.png");
  ImageRGBA8 shot = readPng(dir / "shot.png");
  int right = panelRight(dir / "shot.png");
  EXPECT_LE(compare(shot, renderHeadless(dir, "animated.gltf --time 1.5 " + settings), right).maxOutside, kTolerance);
  EXPECT_GT(compare(shot, renderHeadless(dir, "animated.gltf " + settings), right).maxOutside, 20)
      << "the block did not move";
}

TEST(Viewer, DroppingAMalformedFileKeepsTheSceneAndShowsTheError) {
  auto dir = test::outputDir("viewer_drop");
  std::ofstream(dir / "broken.gltf") << "{ \"asset\": { \"version\": \"2.0\" }, \"meshes\": [ {";
  std::ofstream(dir / "script.txt") << "1 drop " << (dir / "broken.gltf").string() << "\n";
  std::string out = runViewer(dir, "--set voxel.resolution=32 --script script.txt --screenshot shot.png");
  EXPECT_NE(out.find("viewer: error: " + (dir / "broken.gltf").string() + ": not valid JSON"), std::string::npos)
      << out;
  ImageRGBA8 shot = readPng(dir / "shot.png");
  ImageRGBA8 reference = renderHeadless(dir, "--set voxel.resolution=32");
  Comparison c = compare(shot, reference, panelRight(dir / "shot.png"));
  EXPECT_LE(c.maxOutside, kTolerance) << "the previous scene is no longer shown";
  // The panel shows the error: a line of the error colour (red) in the panel's area.
  int red = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < 300; ++x) {
      const uint8_t* p = &shot.pixels[(static_cast<size_t>(y) * shot.width + x) * 4];
      red += p[0] > 200 && p[1] < 120 && p[2] < 120;
    }
  EXPECT_GT(red, 20) << "no error text in the panel";
}

}  // namespace
}  // namespace lucent
