// The regression guard of GI's accuracy: every built-in scene with the default settings (bounce feedback converged),
// against its path-traced reference (tests/references/<scene>_96x54.exr: `lucent reference --spp 8192`, two seeds
// 0.3 % or less apart in mean luminance), and the sunlit courtyard under an environment map as well (the map's
// light through the cones and the sky pixels against the tracer's escaping rays: `lucent reference
// assets/sunlit_courtyard.gltf --environment assets/gradient_sky.hdr`); each also with the fast preset. (The accurate
// preset is measured on the GPU only, bench/presets.json: 256^3 voxels, 16 cones per pixel and every voxel gathering
// every frame to 1e-4 take over ten minutes a scene on llvmpipe.) What is checked, per scene:
//   - the image's mean luminance within the stated bias of the reference's;
//   - the region check: every material covering 1 % of the image or more within +-20 % of the reference's mean
//     luminance over that material's pixels (masks from the visibility buffer's draw ids), except the materials
//     listed as not there yet, which must stay within their own stated range;
//   - HDR-FLIP no worse than the stated bound.
// The bounds are today's errors with a margin for drivers (llvmpipe's rounding of half floats and atomics' order),
// not the targets: docs/ACCURACY.md has the targets and where each scene stands. Not there yet: the Cornell box's red
// wall (126 %: the rooms' first bounce is too bright), the glossy floor's floor (55 % of the reference: the surface
// lift bends its cones away from the emissive cubes on its horizon, cause 4) and white cubes (175 %), whose errors
// cancel in the image's mean, and the open-plane dome's ground (61 %: cones pass through its shell; the image
// -22 %). (Until the masks followed the visibility buffer's draw index to its draw, Renderer::readMaterials named the
// Cornell box's materials wrongly: its red wall read 169 % before cause 0 of docs/ACCURACY.md was fixed, unchecked.)
#include <cmath>
#include <map>

#include "gpu_test.h"
#include "metrics/image_metrics.h"
#include "render/renderer.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class AccuracyTest : public test::GpuTest {};

struct OpenRegion {
  std::string material;
  double low, high;  // its luminance over the reference's, today's with a margin
};

struct AccuracyCase {
  std::string scene;
  double biasLow, biasHigh;  // relative bias bounds (test - reference) / reference
  double hdrFlip;            // upper bound
  std::vector<OpenRegion> open;
  std::string environment;  // an environment map in assets/ around the scene, or none; the reference is
                            // tests/references/<scene>_<map's stem>_96x54.exr, rendered under the same map
  std::string preset;       // a preset of the settings (render/settings.h), or none: the defaults
  std::string reference() const {
    return environment.empty() ? scene : scene + "_" + std::filesystem::path(environment).stem().string();
  }
  std::string name() const { return preset.empty() ? reference() : reference() + "_" + preset; }
};

void PrintTo(const AccuracyCase& c, std::ostream* os) { *os << c.name(); }

double luminance(const ImageRGBA32F& image, size_t pixel) {
  const float* p = &image.pixels[pixel * 4];
  return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Measured at 96x54 on llvmpipe (bias, HDR-FLIP): the bounds leave a point or two of bias and 0.03 of HDR-FLIP.
const std::vector<AccuracyCase> kCases = {
    {"cornell_box", -0.05, 0.05, 0.24, {{"red", 1.1, 1.35}}, "", ""},
    {"furnace_box", -0.03, 0.03, 0.04, {}, "", ""},
    {"sunlit_courtyard", -0.05, 0.05, 0.31, {}, "", ""},
    {"glossy_floor_cubes", -0.05, 0.05, 0.56, {{"glossy_floor", 0.53, 0.8}, {"white", 1.2, 1.75}}, "", ""},
    {"open_plane_dome", -0.25, -0.18, 0.24, {{"ground", 0.55, 0.8}}, "", ""},
    // The sky's light, the same in both renderers (issue 20): the courtyard under assets/gradient_sky.hdr, its sun
    // kept, so the open half's sky and the cones that leave the volume for it are checked beside the sun's bounces.
    {"sunlit_courtyard", -0.05, 0.05, 0.28, {}, "gradient_sky.hdr", ""},
    // The fast preset (64^3 voxels, 4 cones traced per 4x4 block, coarse steps): brighter in the rooms, whose cones
    // see less of the walls through the coarse volume (Cornell +13 %, its red wall 154 %, the glossy floor's white
    // cubes 240 %).
    {"cornell_box", 0.10, 0.16, 0.30, {{"red", 1.4, 1.7}, {"green", 1.15, 1.4}}, "", "fast"},
    {"furnace_box", -0.03, 0.03, 0.04, {}, "", "fast"},
    {"sunlit_courtyard", -0.05, 0.05, 0.34, {}, "", "fast"},
    {"glossy_floor_cubes", -0.05, 0.05, 0.59, {{"glossy_floor", 0.45, 0.6}, {"white", 2.1, 2.7}}, "", "fast"},
    {"open_plane_dome", -0.20, -0.15, 0.19, {{"ground", 0.6, 0.8}}, "", "fast"},
    {"sunlit_courtyard", -0.05, 0.05, 0.28, {}, "gradient_sky.hdr", "fast"},
};

class DefaultsAgainstReference : public AccuracyTest, public ::testing::WithParamInterface<AccuracyCase> {};

TEST_P(DefaultsAgainstReference, MeanRegionsAndFlipStayWithinTheirBounds) {
  const AccuracyCase& c = GetParam();
  auto root = std::filesystem::path(LUCENT_SOURCE_DIR);
  Scene scene = loadGltf(root / "assets" / (c.scene + ".gltf"));
  if (!c.environment.empty()) setEnvironment(scene, loadEnvironment(root / "assets" / c.environment));
  ImageRGBA32F reference = readExr(root / "tests/references" / (c.reference() + "_96x54.exr"));
  ASSERT_EQ(reference.width, 96);
  Settings settings;
  if (!c.preset.empty()) applyPreset(settings, c.preset);
  Renderer renderer(scene, settings);
  CameraView view = sceneCamera(scene, 0, 96.0f / 54.0f);
  int frames = renderer.settle(view, 96, 54);
  ASSERT_TRUE(renderer.settled()) << "not settled after " << frames << " frames";
  ImageRGBA32F image = renderer.readHdr();
  ImageComparison m = compareImages(image, reference, c.scene, "reference");
  double flip = m.hdrFlip ? m.hdrFlip->map.mean : 1.0;
  std::printf("%s: bias %+.2f %%, HDR-FLIP %.3f, relMSE %.3f after %d frames\n", c.name().c_str(), 100 * m.bias, flip,
              m.relMse, frames);
  EXPECT_GE(m.bias, c.biasLow);
  EXPECT_LE(m.bias, c.biasHigh);
  EXPECT_LE(flip, c.hdrFlip);

  std::vector<int> materials = renderer.readMaterials();
  ASSERT_EQ(materials.size(), static_cast<size_t>(96 * 54));
  std::map<int, std::pair<double, double>> sums;  // material: (test, reference) luminance
  std::map<int, size_t> counts;
  for (size_t p = 0; p < materials.size(); ++p) {
    if (materials[p] < 0) continue;
    sums[materials[p]].first += luminance(image, p);
    sums[materials[p]].second += luminance(reference, p);
    ++counts[materials[p]];
  }
  size_t checked = 0;
  for (const auto& [material, sum] : sums) {
    if (counts[material] * 100 < materials.size() || sum.second <= 0.0) continue;
    double ratio = sum.first / sum.second;
    std::printf("  material %d (%s): %zu pixels, %.1f %% of the reference\n", material,
                scene.materials[static_cast<size_t>(material)].name.c_str(), counts[material], 100 * ratio);
    ++checked;
    const std::string& name = scene.materials[static_cast<size_t>(material)].name;
    double low = 0.8, high = 1.2;
    for (const OpenRegion& open : c.open)
      if (open.material == name) low = open.low, high = open.high;
    EXPECT_GT(ratio, low) << name;
    EXPECT_LT(ratio, high) << name;
  }
  EXPECT_GT(checked, 0u);
}

INSTANTIATE_TEST_SUITE_P(BuiltInScenes, DefaultsAgainstReference, ::testing::ValuesIn(kCases),
                         [](const auto& param) { return param.param.name(); });

}  // namespace
}  // namespace lucent
