// Forward shading against independent answers: it equals deferred shading up to the G-buffer's quantization, MSAA
// resolves each pixel to its covered fraction of samples, and alpha-blended surfaces composite back to front by
// the "over" operator. (Light lists: light_culling_test.cpp; the look of MSAA and blending: golden_test.cpp.)
#include <algorithm>
#include <cmath>
#include <set>

#include "gpu_test.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class ForwardTest : public test::GpuTest {};

// An orthographic camera at z = 2 looking down -z at the square [-1, 1]^2.
void addFrontCamera(test::SceneBuilder& b) {
  Camera camera;
  camera.perspective = false;
  camera.xmag = camera.ymag = 1.0f;
  camera.znear = 0.1f;
  camera.zfar = 10.0f;
  b.addCamera(camera, {0, 0, 2}, {0, 0, 0});
}

ImageRGBA32F render(const Scene& scene, const Settings& settings, int width, int height, int camera = 0) {
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, camera, static_cast<float>(width) / static_cast<float>(height)), width, height);
  return renderer.readHdr();
}

// Deferred (a) against forward (b) shading of the same frame: deferred shading reads albedo from an sRGB8 target (a
// relative step of up to ~1.5% in dark values), a 16-bit octahedral normal and a position reconstructed from 32-bit
// depth; forward shading has them unquantized. The mean relative difference stays under 1%; a pixel may differ by
// more along a silhouette or a shadow edge, where the reconstructed position crosses it, so 2% of pixels may exceed
// 5%.
void expectEqualUpToTheGBufferQuantization(const ImageRGBA32F& a, const ImageRGBA32F& b) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  double sum = 0, reference = 0;
  int over = 0, pixels = 0;
  for (size_t i = 0; i < a.pixels.size(); i += 4) {
    double la = a.pixels[i] + a.pixels[i + 1] + a.pixels[i + 2], lb = b.pixels[i] + b.pixels[i + 1] + b.pixels[i + 2];
    sum += std::abs(la - lb);
    reference += la;
    over += std::abs(la - lb) > 0.05 * std::max(la, 1e-3);
    ++pixels;
  }
  EXPECT_LT(sum / reference, 0.01);
  EXPECT_LT(over, pixels / 50);
}

TEST_F(ForwardTest, ForwardEqualsDeferredUpToTheGBufferQuantization) {
  Scene scene = loadDefaultScene();
  Settings deferred;
  applySetting(deferred, "voxel.enabled=false");
  applySetting(deferred, "lights.culling=brute-force");
  Settings forward = deferred;
  applySetting(forward, "render.shading=forward");
  ImageRGBA32F a = render(scene, deferred, 128, 128), b = render(scene, forward, 128, 128);
  expectEqualUpToTheGBufferQuantization(a, b);
}

// With voxel GI: forward shading's opaque surfaces read the indirect light the compute cone passes traced over
// its cone g-buffer (passes/cone_gbuffer.h), deferred shading's over its G-buffer: the same cones from the same
// surfaces, so the images agree as closely as without GI. (Before, forward traced per fragment: 35x slower on
// compute-first GPUs, docs/HISTORY.md.) The cone passes must have run in the forward frame.
TEST_F(ForwardTest, ForwardGiEqualsDeferredGi) {
  Scene scene = loadDefaultScene();
  Settings deferred;
  applySetting(deferred, "voxel.resolution=32");
  applySetting(deferred, "lights.culling=brute-force");
  Settings forward = deferred;
  applySetting(forward, "render.shading=forward");
  ImageRGBA32F a = render(scene, deferred, 128, 128);
  Renderer renderer(scene, forward);
  renderer.render(sceneCamera(scene, 0, 1.0f), 128, 128);
  const auto& passes = renderer.timers().passesThisFrame();
  for (const char* pass : {"cone g-buffer", "cone tracing", "cone upsampling", "forward shading"})
    EXPECT_NE(std::find(passes.begin(), passes.end(), pass), passes.end()) << pass;
  // The same bounds as without GI: GI adds no difference of its own.
  expectEqualUpToTheGBufferQuantization(a, renderer.readHdr());
}

// An emissive triangle (radiance 1 in red, black base colour, no lights) over a black background: with N samples a
// pixel resolves to k/N for the k samples the triangle covers.
TEST_F(ForwardTest, MsaaResolvesToTheCoveredFractionOfSamples) {
  test::SceneBuilder b;
  Material glow;
  glow.baseColorFactor = glm::vec4(0, 0, 0, 1);
  glow.emissiveFactor = glm::vec3(1, 0, 0);
  glow.metallic = 0.0f;
  b.addTriangle({-0.9f, -0.8f, 0}, {0.85f, -0.3f, 0}, {-0.2f, 0.9f, 0}, b.addMaterial(glow));
  addFrontCamera(b);
  Scene scene = b.build();
  for (int requested : {1, 2, 4, 8}) {
    SCOPED_TRACE(requested);
    int samples = requested;
    Settings settings;
    applySetting(settings, "voxel.enabled=false");
    applySetting(settings, "render.shading=forward");
    applySetting(settings, "render.msaa=" + std::to_string(requested));
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), 48, 48);
    ImageRGBA32F image = renderer.readHdr();
    // A request past the driver's maximum (llvmpipe: 4) is clamped to it; below, GL may give more samples than
    // asked (the next count it supports: llvmpipe gives 4 for 2). The resolve is then in steps of what it gave.
    EXPECT_GE(renderer.msaaSamples(), std::min(requested, Renderer::maxMsaaSamples()));
    EXPECT_LE(renderer.msaaSamples(), std::max(requested, Renderer::maxMsaaSamples()));
    samples = renderer.msaaSamples();
    std::set<int> levels;
    int off = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
      float k = image.pixels[i] * static_cast<float>(samples);
      int nearest = static_cast<int>(std::lround(k));
      off += std::abs(k - static_cast<float>(nearest)) > 1e-2f;  // half-float rounding of k/N
      levels.insert(nearest);
      EXPECT_EQ(image.pixels[i + 1], 0.0f);
    }
    EXPECT_EQ(off, 0);
    EXPECT_TRUE(levels.count(0) && levels.count(samples));  // outside and inside
    if (samples > 1) {
      EXPECT_GE(levels.size(), std::min<size_t>(static_cast<size_t>(samples) + 1, 4)) << "edge pixels between 0 and 1";
    } else {
      EXPECT_EQ(levels.size(), 2u);
    }
  }
}

// Two emissive, alpha-blended quads over a coloured background, listed nearest first (so drawing in scene order
// would be wrong): where they overlap, near over (far over background).
TEST_F(ForwardTest, BlendedSurfacesCompositeBackToFront) {
  test::SceneBuilder b;
  auto pane = [&](glm::vec3 emission, float alpha) {
    Material m;
    m.baseColorFactor = glm::vec4(0, 0, 0, alpha);
    m.emissiveFactor = emission;
    m.metallic = 0.0f;
    m.alphaMode = AlphaMode::blend;
    return b.addMaterial(m);
  };
  b.addQuad({0.3f, 0, -1}, {0.6f, 0, 0}, {0, 0.6f, 0}, pane({0, 1, 0}, 0.25f));  // near, right
  b.addQuad({-0.3f, 0, -2}, {0.6f, 0, 0}, {0, 0.6f, 0}, pane({1, 0, 0}, 0.5f));  // far, left
  addFrontCamera(b);
  Scene scene = b.build();
  Settings settings;
  applySetting(settings, "voxel.enabled=false");
  applySetting(settings, "render.shading=forward");
  applySetting(settings, "render.background=[0.25, 0.5, 0.75]");
  ImageRGBA32F image = render(scene, settings, 40, 40);
  auto at = [&](float x, float y) {  // x, y in [-1, 1], y up
    int px = static_cast<int>((x * 0.5f + 0.5f) * 40), py = static_cast<int>((0.5f - y * 0.5f) * 40);
    const float* p = &image.pixels[(static_cast<size_t>(py) * 40 + px) * 4];
    return glm::vec3(p[0], p[1], p[2]);
  };
  const glm::vec3 background(0.25f, 0.5f, 0.75f), red(1, 0, 0), green(0, 1, 0);
  glm::vec3 farOnly = 0.5f * red + 0.5f * background;
  glm::vec3 nearOnly = 0.25f * green + 0.75f * background;
  glm::vec3 both = 0.25f * green + 0.75f * farOnly;
  auto expectNear = [](glm::vec3 actual, glm::vec3 expected) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual[c], expected[c], 2e-3f) << "channel " << c;  // half floats
  };
  expectNear(at(-0.95f + 0.1f, 0.0f), farOnly);
  expectNear(at(0.75f, 0.0f), nearOnly);
  expectNear(at(0.0f, 0.0f), both);
  expectNear(at(0.0f, 0.9f), background);
}

}  // namespace
}  // namespace lucent
