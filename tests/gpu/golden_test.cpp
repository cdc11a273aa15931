// Golden images of the built-in default scene, and of transparent panes in a room. There is no analytic answer for
// whole scenes, so these catch regressions; lighting_test.cpp checks the lighting itself against analytic answers
// and forward_test.cpp MSAA's resolve and blending's composition. On llvmpipe a 2x MSAA request is given 4 samples
// and 8x is clamped to 4 (forward_test.cpp checks both rules), so those goldens show 4x here.
// Regenerate after an intended change with LUCENT_UPDATE_GOLDEN=1 and look at the image before committing it.
#include <cstdlib>

#include "gpu_test.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

struct Difference {
  double meanAbsolute = 0;  // in 8-bit steps, over all channels
  int maxAbsolute = 0;
  double fractionOver = 0;  // pixels with any channel differing by more than the per-pixel threshold
  ImageRGBA8 diff;          // |a - b| * 8 for looking at
};

Difference compareImages(const ImageRGBA8& a, const ImageRGBA8& b, int threshold) {
  Difference d;
  d.diff = ImageRGBA8{a.width, a.height, std::vector<uint8_t>(a.pixels.size(), 255)};
  size_t pixels = static_cast<size_t>(a.width) * a.height, over = 0;
  double sum = 0;
  for (size_t i = 0; i < pixels; ++i) {
    bool pixelOver = false;
    for (int c = 0; c < 3; ++c) {
      int delta = std::abs(int(a.pixels[i * 4 + c]) - int(b.pixels[i * 4 + c]));
      sum += delta;
      d.maxAbsolute = std::max(d.maxAbsolute, delta);
      pixelOver |= delta > threshold;
      d.diff.pixels[i * 4 + c] = static_cast<uint8_t>(std::min(delta * 8, 255));
    }
    over += pixelOver;
  }
  d.meanAbsolute = sum / (3.0 * static_cast<double>(pixels));
  d.fractionOver = static_cast<double>(over) / static_cast<double>(pixels);
  return d;
}

struct GoldenCase {
  std::string name;                   // tests/golden/<name>.png
  std::vector<std::string> settings;  // --set style assignments
  bool panes = false;                 // the transparent-panes scene instead of the Cornell box
};

// A grey room lit by a point light, seen through three alpha-blended panes at different depths (red, green and
// blue, alpha 0.3 to 0.6, one double-sided and seen from behind) in front of a white block.
Scene transparentPanes() {
  test::SceneBuilder b;
  Material wall;
  wall.baseColorFactor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
  wall.metallic = 0.0f;
  wall.roughness = 0.8f;
  b.addBox({-1, 0, -1}, {1, 2, 1}, true, b.addMaterial(wall));
  Material block = wall;
  block.baseColorFactor = glm::vec4(0.9f, 0.9f, 0.9f, 1.0f);
  b.addBox({-0.2f, 0, -0.6f}, {0.2f, 0.8f, -0.2f}, false, b.addMaterial(block));
  auto pane = [&](glm::vec3 color, float alpha, bool doubleSided) {
    Material m;
    m.baseColorFactor = glm::vec4(color, alpha);
    m.metallic = 0.0f;
    m.roughness = 0.3f;
    m.alphaMode = AlphaMode::blend;
    m.doubleSided = doubleSided;
    return b.addMaterial(m);
  };
  b.addQuad({-0.35f, 0.7f, 0.0f}, {0.3f, 0, 0}, {0, 0.4f, 0}, pane({1, 0.1f, 0.1f}, 0.5f, false));
  b.addQuad({0.0f, 0.9f, 0.3f}, {0.3f, 0, 0}, {0, 0.4f, 0}, pane({0.1f, 1, 0.1f}, 0.3f, false));
  b.addQuad({0.35f, 0.7f, -0.1f}, {0, 0.4f, 0}, {0.3f, 0, 0}, pane({0.1f, 0.1f, 1}, 0.6f, true));  // faces away
  Light light;
  light.type = LightType::point;
  light.intensity = 3.0f;
  light.range = 5.0f;
  b.addLight(light, {0.3f, 1.7f, 0.5f}, {0, -1, 0});
  Camera camera;
  camera.yfov = 1.0f;
  b.addCamera(camera, {0, 1.0f, 0.95f}, {0, 0.7f, -0.5f});
  return b.build();
}

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

// Small volumes and images keep llvmpipe fast; the tolerances below are the same for every case.
const std::vector<GoldenCase> kGoldenCases = {
    {"cornell_box_direct_128", {"voxel.enabled=false"}},
    {"cornell_box_gi_128", {"voxel.resolution=64"}},
    // No gather in the volume: the light the cones see is the sources' direct light and emission only.
    {"cornell_box_gi_no_gather_128", {"voxel.resolution=64", "voxel.feedback=false", "voxel.bounces=0"}},
    {"cornell_box_gi_scatter_128", {"voxel.resolution=64", "voxel.injection=shadow-map-scatter"}},
    {"cornell_box_indirect_128", {"voxel.resolution=64", "render.debugView=indirect"}},
    {"cornell_box_ao_128", {"voxel.resolution=64", "render.debugView=ambient-occlusion"}},
    {"cornell_box_voxel_albedo_128", {"voxel.resolution=64", "render.debugView=voxel-albedo"}},
    {"cornell_box_voxel_radiance_l1_py_128",
     {"voxel.resolution=64", "render.debugView=voxel-radiance", "render.voxelViewLevel=1",
      "render.voxelViewDirection=3"}},
    {"cornell_box_forward_msaa4_gi_128", {"voxel.resolution=64", "render.shading=forward", "render.msaa=4"}},
    {"cornell_box_forward_msaa2_direct_128", {"voxel.enabled=false", "render.shading=forward", "render.msaa=2"}},
    {"cornell_box_clustered_forward_msaa8_128",
     {"voxel.enabled=false", "render.shading=forward", "render.msaa=8", "lights.culling=clustered",
      "lights.randomCount=300", "lights.randomRange=0.3"}},
    {"transparent_panes_forward_msaa4_128", {"voxel.enabled=false", "render.shading=forward", "render.msaa=4"}, true},
    {"transparent_panes_forward_gi_128", {"voxel.resolution=64", "render.shading=forward"}, true},
};

class GoldenImages : public test::GpuTest, public ::testing::WithParamInterface<GoldenCase> {};

TEST_P(GoldenImages, DefaultSceneMatchesGolden) {
  const GoldenCase& c = GetParam();
  Scene scene = c.panes ? transparentPanes() : loadDefaultScene();
  Settings settings;
  for (const std::string& assignment : c.settings) applySetting(settings, assignment);
  Renderer renderer(scene, settings);
  renderer.settle(sceneCamera(scene, 0, 1.0f), 128, 128);  // as `lucent render` draws it: the bounce light converged
  ImageRGBA8 image = renderer.readLdr();
  auto golden = std::filesystem::path(LUCENT_SOURCE_DIR) / "tests/golden" / (c.name + ".png");
  if (const char* update = std::getenv("LUCENT_UPDATE_GOLDEN"); update && *update == '1') {
    writePng(golden, image);
    GTEST_SKIP() << "wrote " << golden;  // only when asked to regenerate; never on CI
  }
  ImageRGBA8 expected = readPng(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  // Tolerances absorb what differs between drivers and LLVM versions, not lighting changes:
  // - per pixel, 3 of 255: rounding of half-float HDR, sRGB encode and transcendental approximations;
  // - at most 0.5% of pixels beyond that: rasterization differences along silhouettes and shadow edges
  //   (one 128-pixel edge is ~0.8% of the image, so a shifted edge of one object still fails);
  // - mean error 0.5 steps: catches a global brightness or tone-mapping change;
  // - max error 96 steps: a silhouette pixel may flip between a wall and a block.
  // GI images also carry the order of atomic averaging (which fragment lands last in a voxel), which moves a voxel's
  // 8-bit average by at most a step or two: well inside the per-pixel threshold after cone filtering.
  Difference d = compareImages(image, expected, 3);
  bool pass = d.fractionOver <= 0.005 && d.meanAbsolute <= 0.5 && d.maxAbsolute <= 96;
  if (!pass) {
    auto dir = test::outputDir("golden");
    writePng(dir / (c.name + ".actual.png"), image);
    writePng(dir / (c.name + ".diff.png"), d.diff);
  }
  EXPECT_TRUE(pass) << "fraction over threshold " << d.fractionOver << ", mean " << d.meanAbsolute << ", max "
                    << d.maxAbsolute << "; actual and diff images in " << test::outputDir("golden");
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenImages, ::testing::ValuesIn(kGoldenCases),
                         [](const auto& testInfo) { return testInfo.param.name; });

}  // namespace
}  // namespace lucent
