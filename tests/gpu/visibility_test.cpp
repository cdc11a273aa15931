// The visibility G-buffer (render.gbuffer = visibility: one raster pass of draw + triangle ids, resolved per
// material in compute) against the raster G-buffer (depth pre-pass + a fragment shader per draw), an independent
// path through the hardware's attribute interpolation and texture derivatives. Every G-buffer channel is compared
// through its debug view, pixel by pixel, on a scene with textured, normal-mapped, alpha-masked, emissive and
// double-sided materials seen in perspective. These comparisons draw the visibility buffer with the hardware
// rasterizer; the compute rasterizer (render.rasterizer = compute) is compared with it, id by id, at the end.
#include <algorithm>
#include <cmath>

#include "gpu_test.h"
#include "platform/gl_info.h"
#include "render/draw_chunks.h"
#include "render/gpu_scene.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class VisibilityTest : public test::GpuTest {};

constexpr int kSize = 96;

// A 64x64 image whose channels are smooth functions of the texel: what it shows barely depends on the mip level
// sampled (a 2x2 box filter keeps a linear ramp; the sRGB base colour's decoding bends it a little), so both paths
// must agree to rounding.
Image ramp(const std::string& name, glm::vec3 dx, glm::vec3 dy, glm::vec3 base, uint8_t alpha = 255) {
  Image image{name, 64, 64, {}};
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      glm::vec3 c =
          glm::clamp(base + dx * (static_cast<float>(x) / 63.0f) + dy * (static_cast<float>(y) / 63.0f), 0.0f, 1.0f);
      for (int k = 0; k < 3; ++k) image.rgba.push_back(static_cast<uint8_t>(std::lround(c[k] * 255.0f)));
      image.rgba.push_back(alpha);
    }
  return image;
}

// 1-texel black and white cells: each mip level differs, so this shows the level of detail each path picks.
Image checker() {
  Image image{"checker", 64, 64, {}};
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      uint8_t v = (x + y) % 2 ? 255 : 0;
      image.rgba.insert(image.rgba.end(), {v, v, v, 255});
    }
  return image;
}

// Alpha holes: a 4x4 pattern of opaque and clear cells (nearest filtering keeps the edges sharp at every level).
Image holes() {
  Image image{"holes", 16, 16, {}};
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      bool open = ((x / 4) + (y / 4)) % 2 == 0;
      image.rgba.insert(image.rgba.end(), {230, 120, 40, static_cast<uint8_t>(open ? 0 : 255)});
    }
  return image;
}

Scene testScene(bool checkerFloor) {
  test::SceneBuilder b;
  Scene& s = b.scene;
  // Isotropic filtering, stated so that the comparison means the same on any driver: llvmpipe's anisotropic filter
  // in a compute shader takes its footprint from a SIMD vector's lanes (with 8x: mean 0.016 and max 0.53 against the
  // raster path here, only in tiles where several materials meet, whose lanes hold unrelated triangles; 0.001 / 0.07
  // isotropic), which is why the engine filters isotropically there anyway (platform/gl_info.h). The GPU run
  // compares the two paths on Sponza with the default 8x (docs/BENCHMARKS.md).
  s.samplers.push_back(SamplerDesc{Filter::linear, Filter::linear, true, Wrap::clampToEdge, Wrap::clampToEdge, 1.0f});
  s.samplers.push_back(SamplerDesc{Filter::nearest, Filter::nearest, false, Wrap::repeat, Wrap::repeat, 1.0f});
  s.samplers.push_back(SamplerDesc{Filter::linear, Filter::linear, true, Wrap::repeat, Wrap::repeat, 1.0f});
  s.images.push_back(ramp("base ramp", {0.9f, 0, 0}, {0, 0.8f, 0}, {0.05f, 0.1f, 0.4f}));
  s.images.push_back(ramp("normal ramp", {0.3f, 0, 0}, {0, 0.3f, 0}, {0.35f, 0.35f, 1.0f}));
  s.images.push_back(ramp("metallic-roughness ramp", {0, 0.7f, 0}, {0, 0, 0.9f}, {0, 0.2f, 0.05f}));
  s.images.push_back(checker());
  s.images.push_back(holes());
  s.images.push_back(ramp("emissive ramp", {0.5f, 0, 0}, {0, 0, 0.5f}, {0.2f, 0.3f, 0.1f}));

  Material floor;
  floor.baseColor = {checkerFloor ? 3 : 0, checkerFloor ? 2 : 0};
  floor.normal = {1, 0};
  floor.metallicRoughness = {2, 0};
  floor.occlusion = {2, 0};  // red channel of the same ramp
  int mFloor = b.addMaterial(floor);
  Material masked;
  masked.baseColor = {4, 1};
  masked.alphaMode = AlphaMode::mask;
  masked.emissiveFactor = {1.0f, 0.5f, 0.25f};
  masked.emissive = {5, 0};
  masked.metallic = 0.0f;
  masked.roughness = 0.6f;
  int mMasked = b.addMaterial(masked);
  Material twoSided;
  twoSided.baseColorFactor = {0.2f, 0.7f, 0.3f, 1.0f};
  twoSided.doubleSided = true;
  twoSided.metallic = 0.3f;
  twoSided.roughness = 0.4f;
  int mTwoSided = b.addMaterial(twoSided);

  b.addQuad({0, 0, -3}, {4, 0, 0}, {0, 0, -5}, mFloor);               // the floor y = 0 from z = -8 to 2, facing +y
  b.addQuad({-0.8f, 0.9f, -1}, {0.7f, 0, 0}, {0, 0.7f, 0}, mMasked);  // facing the camera
  b.addQuad({1.0f, 0.8f, -2}, {0, 0.6f, 0}, {0.5f, 0, -0.5f}, mTwoSided);  // turned so the camera sees its back
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 3.0f;
  b.addLight(sun, {0, 5, 0}, glm::normalize(glm::vec3(0.3f, -1.0f, -0.4f)));
  Light lamp;
  lamp.intensity = 4.0f;
  b.addLight(lamp, {0.5f, 1.2f, -1.0f}, {0, -1, 0});
  Camera camera;
  camera.yfov = 1.0f;
  camera.znear = 0.05f;
  camera.zfar = 100.0f;
  b.addCamera(camera, {0, 1.4f, 2.5f}, {0, 0.3f, -2});
  return b.build();
}

ImageRGBA32F render(const Scene& scene, GBufferPath path, const std::string& view, bool packed = true,
                    bool cullAndSort = true, VisibilityRasterizer rasterizer = VisibilityRasterizer::hardware) {
  Settings settings;
  settings.voxel.enabled = false;
  settings.render.gbuffer = path;
  settings.render.rasterizer = rasterizer;
  settings.render.visibilityPacking = packed;
  settings.render.frustumCulling = cullAndSort;
  settings.render.frontToBack = cullAndSort;
  applySetting(settings, "render.debugView=" + view);
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, 1.0f), kSize, kSize);
  return renderer.readHdr();
}

struct Difference {
  float max = 0.0f, mean = 0.0f;
  std::vector<float> perPixel;
};

// Largest channel difference per pixel (rgb).
Difference compare(const ImageRGBA32F& a, const ImageRGBA32F& b) {
  Difference d;
  for (size_t p = 0; p < a.pixels.size() / 4; ++p) {
    float m = 0.0f;
    for (size_t c = 0; c < 3; ++c) m = std::max(m, std::abs(a.pixels[4 * p + c] - b.pixels[4 * p + c]));
    d.perPixel.push_back(m);
    d.max = std::max(d.max, m);
    d.mean += m;
  }
  d.mean /= static_cast<float>(std::max<size_t>(d.perPixel.size(), 1));
  return d;
}

TEST_F(VisibilityTest, CoversExactlyTheRasterPixelsAtTheSameDepth) {
  Scene scene = testScene(false);
  ImageRGBA32F raster = render(scene, GBufferPath::raster, "depth");
  ImageRGBA32F visibility = render(scene, GBufferPath::visibility, "depth");
  int surface = 0;
  for (size_t p = 0; p < raster.pixels.size(); p += 4) {
    surface += raster.pixels[p] > 0.0f;
    ASSERT_EQ(raster.pixels[p], visibility.pixels[p]) << "pixel " << p / 4;  // one vertex shader, one rasterizer
  }
  // The scene fills most of the image, and the masked quad's holes show the floor behind it.
  EXPECT_GT(surface, kSize * kSize / 2);
  EXPECT_LT(surface, kSize * kSize);
}

TEST_F(VisibilityTest, EveryGBufferChannelMatchesTheRasterGBuffer) {
  Scene scene = testScene(false);
  // Tolerances: the albedo target is 8-bit sRGB (one step is up to 0.013 in linear near 1) and the resolve's
  // barycentrics come from a ray/plane hit in float rather than the rasterizer's interpolation, which moves a texel
  // lookup by a fraction of a texel on a ramp of at most 0.9 per 64 texels; 0.02 holds both. Normals are 16-bit
  // octahedral (1e-4) after normal mapping with the same ramp.
  for (bool packed : {true, false}) {  // draw and triangle in one R32UI word (this scene fits) or in RG32UI
    SCOPED_TRACE(packed ? "R32UI" : "RG32UI");
    for (const char* view : {"albedo", "normal", "roughness", "metallic", "emissive"}) {
      ImageRGBA32F a = render(scene, GBufferPath::raster, view),
                   b = render(scene, GBufferPath::visibility, view, packed);
      Difference d = compare(a, b);
      EXPECT_LT(d.max, 0.02f) << view << ": mean " << d.mean;
    }
  }
}

TEST_F(VisibilityTest, TextureLevelOfDetailFollowsTheRasterizer) {
  // The checker's levels differ (black and white at level 0, grey above), so this measures which level each path
  // samples. The rasterizer takes derivatives per 2x2 quad, the resolve per pixel (the rays through the next pixel
  // right and up): they differ where the level changes between neighbouring pixels. Measured on llvmpipe: mean
  // 0.0010, max 0.068; the limits hold the mean to 0.003 and no pixel past 0.15 (a level's contrast here is 0.5).
  Scene scene = testScene(true);
  Difference d =
      compare(render(scene, GBufferPath::raster, "albedo"), render(scene, GBufferPath::visibility, "albedo"));
  EXPECT_LT(d.mean, 0.003f);
  EXPECT_LT(d.max, 0.15f);
}

TEST_F(VisibilityTest, LitImageMatchesTheRasterGBuffer) {
  // A sun with its shadow map and a point light over the same G-buffer: within the tolerances above, relative to
  // the brightest pixel.
  Scene scene = testScene(false);
  ImageRGBA32F raster = render(scene, GBufferPath::raster, "final");
  Difference d = compare(raster, render(scene, GBufferPath::visibility, "final"));
  float peak = *std::max_element(raster.pixels.begin(), raster.pixels.end());
  EXPECT_GT(peak, 0.0f);
  EXPECT_LT(d.max / peak, 0.03f) << "mean " << d.mean;
}

// A bumpy 24 x 10 m terrain of 19,200 flat-shaded triangles in one draw, wider than the view: GpuScene splits it
// into chunks of neighbouring triangles, camera passes cull the chunks outside the view and draw the rest nearest
// first. The hills hide parts of the terrain behind them, so the order matters for which fragments are shaded.
Scene terrainScene() {
  test::SceneBuilder b;
  Material ground;
  ground.baseColorFactor = {0.6f, 0.5f, 0.3f, 1.0f};
  int m = b.addMaterial(ground);
  std::vector<std::array<glm::vec3, 3>> triangles;
  const int nx = 120, nz = 80;
  auto at = [](int i, int k) {
    float x = -12.0f + 24.0f * float(i) / nx, z = -8.0f + 10.0f * float(k) / nz;
    return glm::vec3(x, 0.4f * std::sin(1.7f * x) * std::cos(1.3f * z) + 0.1f * std::sin(5.0f * x + 3.0f * z), z);
  };
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k)});
      triangles.push_back({at(i + 1, k), at(i, k + 1), at(i + 1, k + 1)});
    }
  b.addTriangles(triangles, m);
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 3.0f;
  b.addLight(sun, {0, 5, 0}, glm::normalize(glm::vec3(0.3f, -1.0f, -0.4f)));
  Camera camera;
  camera.yfov = 0.8f;
  camera.znear = 0.05f;
  camera.zfar = 100.0f;
  b.addCamera(camera, {0, 1.0f, 2.5f}, {0, 0.2f, -2});
  return b.build();
}

TEST_F(VisibilityTest, CulledAndSortedChunksDrawTheSameImage) {
  Scene scene = terrainScene();
  {  // The scene exercises both: many chunks, several of them outside the view.
    GpuScene gpuScene(scene);
    CameraView camera = sceneCamera(scene, 0, 1.0f);
    Frustum frustum = Frustum::fromViewProjection(camera.projection * camera.view);
    size_t outside = 0;
    for (const DrawChunk& chunk : gpuScene.chunks()) outside += frustum.excludes(chunk.worldBounds);
    EXPECT_GE(gpuScene.chunks().size(), 18u);
    EXPECT_GE(outside, 4u);
    EXPECT_LT(outside, gpuScene.chunks().size() / 2);
  }
  // Culled and nearest first, or every chunk in mesh order: the same depth and the same triangle in every pixel
  // (flat normals tell triangles apart), bit for bit, through both G-buffer paths.
  for (GBufferPath path : {GBufferPath::visibility, GBufferPath::raster})
    for (const char* view : {"depth", "normal"}) {
      SCOPED_TRACE(std::string(view) + (path == GBufferPath::visibility ? " visibility" : " raster"));
      ImageRGBA32F all = render(scene, path, view, true, false), culled = render(scene, path, view, true, true);
      ASSERT_EQ(all.pixels.size(), culled.pixels.size());
      size_t differ = 0, surface = 0;
      for (size_t p = 0; p < all.pixels.size(); ++p) differ += all.pixels[p] != culled.pixels[p];
      for (size_t p = 0; p < all.pixels.size(); p += 4) surface += all.pixels[p] != 0.0f;
      EXPECT_EQ(differ, 0u);
      EXPECT_GT(surface, size_t(kSize * kSize / 2));
    }
  // And the visibility path's triangles (chunk offsets included) against the raster G-buffer's: normals within the
  // 16-bit octahedral encoding.
  Difference d =
      compare(render(scene, GBufferPath::raster, "normal"), render(scene, GBufferPath::visibility, "normal"));
  EXPECT_LT(d.max, 0.002f) << "mean " << d.mean;
}

// The compute rasterizer (visibility_raster.comp) against the hardware rasterizer, an independent implementation of
// the same coverage rules: the two visibility buffers and depths, pixel by pixel.
struct Visibility {
  std::vector<float> depth;
  std::vector<uint32_t> ids;
  glm::uvec4 counts{0};
  int width = 0, height = 0;
};

Visibility drawVisibility(const Scene& scene, VisibilityRasterizer rasterizer, int width, int height = 0) {
  if (height == 0) height = width;
  Settings settings;
  settings.voxel.enabled = false;
  settings.render.rasterizer = rasterizer;
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, static_cast<float>(width) / static_cast<float>(height)), width, height);
  return {renderer.readDepth(), renderer.readVisibility(), renderer.rasterCounts(), width, height};
}

struct RasterAgreement {
  size_t surface = 0;          // pixels the hardware covers
  size_t sameId = 0;           // pixels where both name the same triangle (or both nothing)
  size_t edgeShifts = 0;       // pixels that differ, where the compute answer is the hardware's at a neighbouring pixel
  size_t otherwise = 0;        // pixels that differ any other way
  double maxDepthError = 0.0;  // relative, over pixels of the same triangle
};

RasterAgreement agreement(const Visibility& hardware, const Visibility& compute) {
  RasterAgreement a;
  int n = hardware.width, rows = hardware.height;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < n; ++x) {
      size_t p = static_cast<size_t>(y * n + x);
      a.surface += hardware.depth[p] > 0.0f;
      if (hardware.ids[p] == compute.ids[p] && (hardware.depth[p] > 0.0f) == (compute.depth[p] > 0.0f)) {
        ++a.sameId;
        if (hardware.depth[p] > 0.0f)
          a.maxDepthError = std::max(a.maxDepthError, std::abs(double(compute.depth[p]) - double(hardware.depth[p])) /
                                                          double(hardware.depth[p]));
        continue;
      }
      bool neighbour = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int qx = x + dx, qy = y + dy;
          if (qx < 0 || qy < 0 || qx >= n || qy >= rows) continue;
          size_t q = static_cast<size_t>(qy * n + qx);
          neighbour |= hardware.ids[q] == compute.ids[p] && (hardware.depth[q] > 0.0f) == (compute.depth[p] > 0.0f);
        }
      ++(neighbour ? a.edgeShifts : a.otherwise);
    }
  return a;
}

// Measured on llvmpipe: every pixel names the same triangle on both paths in the three scenes at square sizes,
// depths within 4.6e-7 relative (1.8e-6 in the extreme scene, where clipping makes new corners). At 101x37 the
// Cornell box's quad diagonals run through pixel centres: 17 pixels (0.45 %) along them go to the quad's other
// triangle, because llvmpipe decides coverage in fixed point from corners snapped to 1/256 pixel and this path in
// float from the exact corners, and a centre within rounding of an edge can fall either way (each path is still
// watertight on its own). The bounds: no difference but a boundary moved by one pixel, at most 1 % of the pixels
// (or 2) of those, and depth within 4e-6 (the two interpolations round differently; another triangle's depth
// would differ by far more). On an H100 (docs/bench/2026-12-12-h100-gputests/) the ids agree within these bounds too,
// but NVIDIA's depths differ from this path's by up to 3.1e-4 relative: it interpolates depth from corners snapped to
// its subpixel grid (as this path did at first, 1.5e-4 against llvmpipe), so there the depth bound does not hold.
void expectAgreement(const RasterAgreement& a) {
  EXPECT_EQ(a.otherwise, 0u);
  size_t pixels = a.sameId + a.edgeShifts + a.otherwise;
  EXPECT_LE(a.edgeShifts, std::max<size_t>(2, pixels / 100)) << "pixels that agree: " << a.sameId;
  EXPECT_LT(a.maxDepthError, 4e-6);
}

TEST_F(VisibilityTest, ComputeRasterizerMatchesTheHardwareRasterizer) {
  Scene scene = testScene(false);
  Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, kSize);
  Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, kSize);
  RasterAgreement a = agreement(hardware, compute);
  EXPECT_GT(a.surface, size_t(kSize * kSize / 2));
  EXPECT_GT(compute.counts.y, 0u) << "the floor's triangles are large enough for the tile path";
  EXPECT_EQ(compute.counts.z, 0u);
  expectAgreement(a);
}

TEST_F(VisibilityTest, ComputeRasterizerMatchesAtOddViewports) {
  // Not multiples of the 32-pixel tiles or the work groups, one pixel wide or high, and a single pixel.
  Scene scene = loadDefaultScene();
  for (glm::ivec2 size : {glm::ivec2(101, 37), glm::ivec2(1, 50), glm::ivec2(70, 1), glm::ivec2(1, 1)}) {
    SCOPED_TRACE(testing::Message() << size.x << "x" << size.y);
    Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, size.x, size.y);
    Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, size.x, size.y);
    expectAgreement(agreement(hardware, compute));
  }
}

TEST_F(VisibilityTest, ComputeRasterizerMatchesOnTheDefaultScene) {
  Scene scene = loadDefaultScene();
  for (int size : {64, 128}) {
    Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, size);
    Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, size);
    Visibility again = drawVisibility(scene, VisibilityRasterizer::compute, size);
    EXPECT_EQ(again.ids, compute.ids);
    EXPECT_EQ(again.depth, compute.depth);
    RasterAgreement a = agreement(hardware, compute);
    SCOPED_TRACE(size);
    expectAgreement(a);
  }
}

// The extremes: a 20 km ground under the eye (corners far past the guard band, some behind the eye: clipped against
// the near plane and the guard band), a wall from behind the eye to 25 m ahead (clipped against the near plane),
// 1,500 squares stacked in front of the eye, each with the same 35-pixel size on screen (3,000 large triangles: far
// more than the lists of a 64x64 image hold, so most draw themselves), 1,500 more wound away (culled), and a large
// alpha-masked square (its holes drawn by the masked tile path).
Scene extremeScene() {
  test::SceneBuilder b;
  Scene& s = b.scene;
  s.samplers.push_back(SamplerDesc{Filter::nearest, Filter::nearest, false, Wrap::repeat, Wrap::repeat, 1.0f});
  s.images.push_back(holes());
  Material plain;
  plain.baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
  int m = b.addMaterial(plain);
  Material masked;
  masked.baseColor = {0, 0};
  masked.alphaMode = AlphaMode::mask;
  int mMasked = b.addMaterial(masked);
  b.addQuad({0, -1, 0}, {0, 0, 1e4f}, {1e4f, 0, 0}, m);  // facing up
  b.addQuad({1.5f, 0, -10}, {0, 2, 0}, {0, 0, -15}, m);  // facing the eye (-x)
  b.addQuad({-0.6f, -0.2f, -1.5f}, {0.4f, 0, 0}, {0, 0.4f, 0}, mMasked);
  std::vector<std::array<glm::vec3, 3>> squares;
  for (int i = 0; i < 3000; ++i) {
    float z = -2.0f - 0.01f * float(i), h = 0.25f * -z;
    float cx = 0.2f * -z * std::sin(0.7f * float(i)), cy = 0.2f * -z * std::cos(1.3f * float(i));
    glm::vec3 p0(cx - h, cy - h, z), p1(cx + h, cy - h, z), p2(cx + h, cy + h, z), p3(cx - h, cy + h, z);
    if (i % 2 == 0) {
      squares.push_back({p0, p1, p2});
      squares.push_back({p0, p2, p3});
    } else {
      squares.push_back({p0, p2, p1});
      squares.push_back({p0, p3, p2});
    }
  }
  b.addTriangles(squares, m);
  Light sun;
  sun.type = LightType::directional;
  b.addLight(sun, {0, 5, 0}, {0, -1, 0});
  Camera camera;
  camera.yfov = 1.0f;
  camera.znear = 0.05f;
  camera.zfar = 1000.0f;
  b.addCamera(camera, {0, 0, 0}, {0, 0, -1});
  return b.build();
}

TEST_F(VisibilityTest, ComputeRasterizerClipsCullsAndOverflowsLikeTheHardware) {
  Scene scene = extremeScene();
  const int size = 64;
  Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, size);
  Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, size);
  RasterAgreement a = agreement(hardware, compute);
  EXPECT_GT(compute.counts.z, 0u) << "the lists overflowed";
  EXPECT_GT(a.surface, size_t(size * size / 2));
  expectAgreement(a);
}

// An alpha-masked (holes()), double-sided unit sphere of 7,080 small triangles (the mesh of the Khronos
// TransmissionTest's spheres) 4 m in front of a camera at the origin; `texcoords`: with its longitude and latitude
// as texture coordinates, as the Khronos model has them (else zero: the mask reads one texel).
Scene maskedSphere(bool texcoords) {
  test::SceneBuilder b;
  b.scene.images.push_back(holes());
  Material masked;
  masked.baseColor = {0, -1};
  masked.alphaMode = AlphaMode::mask;
  masked.doubleSided = true;
  int m = b.addMaterial(masked);  // the scene's default sampler: trilinear, 8x anisotropic where bounded
  std::vector<std::array<glm::vec3, 3>> triangles;
  std::vector<std::array<glm::vec2, 3>> uvs;
  const int rings = 60, segments = 59;  // 2 x 60 x 59 = 7,080 triangles
  auto point = [](int ring, int segment) {
    float theta = 3.14159265f * float(ring) / float(rings), phi = 6.2831853f * float(segment) / float(segments);
    return glm::vec3(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi) - 4.0f);
  };
  auto uv = [](int ring, int segment) {
    return glm::vec2(float(segment) / float(segments), float(ring) / float(rings));
  };
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < segments; ++k) {
      triangles.push_back({point(r, k), point(r + 1, k), point(r + 1, k + 1)});
      uvs.push_back({uv(r, k), uv(r + 1, k), uv(r + 1, k + 1)});
      triangles.push_back({point(r, k), point(r + 1, k + 1), point(r, k + 1)});
      uvs.push_back({uv(r, k), uv(r + 1, k + 1), uv(r, k + 1)});
    }
  b.addTriangles(triangles, m, texcoords ? uvs : std::vector<std::array<glm::vec2, 3>>{});
  Camera camera;
  camera.yfov = 0.6f;
  camera.znear = 0.01f;
  camera.zfar = 100.0f;
  b.addCamera(camera, {0, 0, 0}, {0, 0, -1});
  return b.build();
}

// maskedSphere(false) in a 16x16 and a 64x64 image: most triangles are smaller than a pixel and take the setup's
// small-triangle path, with the mask's texture fetch in its loop over the box.
TEST_F(VisibilityTest, AnAlphaMaskedMeshOfSmallTrianglesCoversWhatTheHardwareCovers) {
  Scene scene = maskedSphere(false);
  for (int size : {16, 64}) {
    SCOPED_TRACE(size);
    Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, size);
    // Many triangles meet within a pixel here, so the two paths may name different ones where rounding decides (the
    // id check of expectAgreement does not apply); both must cover the same pixels at the sphere's depth.
    Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, size);
    size_t covered = 0, differ = 0;
    double depthError = 0;
    for (size_t p = 0; p < hardware.depth.size(); ++p) {
      bool h = hardware.depth[p] > 0.0f, c = compute.depth[p] > 0.0f;
      covered += h;
      differ += h != c;
      int x = static_cast<int>(p) % size, y = static_cast<int>(p) / size;
      bool interior = x > 0 && y > 0 && x + 1 < size && y + 1 < size;
      for (int dy = -1; dy <= 1 && interior; ++dy)
        for (int dx = -1; dx <= 1; ++dx) interior = interior && hardware.depth[p + dy * size + dx] > 0.0f;
      if (h && c && interior)
        depthError = std::max(
            depthError, std::abs(double(compute.depth[p]) - double(hardware.depth[p])) / double(hardware.depth[p]));
    }
    EXPECT_GT(covered, hardware.depth.size() / 10);
    EXPECT_LE(differ, std::max<size_t>(2, covered / 50));  // silhouette pixels whose centre rounding decides
    // Inside the outline (where a back facet cannot win on one path only), neighbouring facets' planes differ by
    // about their sagitta, 1 m x (1 - cos 1.5 deg) = 3.4e-4 m at 3 m: 1.1e-4 relative.
    EXPECT_LT(depthError, 3e-4);
  }
}

// maskedSphere(true): the same sphere with its texture coordinates, as the Khronos TransmissionTest's masked
// spheres have them. On llvmpipe before Mesa 25.1 an anisotropic sampler made the compute rasterizer's alpha test
// slow and wrong: the driver's filter takes the footprint from the coordinates of neighbouring SIMD lanes (here
// unrelated triangles), not from the gradients the shader gives, and visits every texel of its box unbounded by the
// maximum anisotropy (that model took minutes at 16x16). Where the driver's filter is unbounded, material textures
// are filtered isotropically (platform/gl_info.h), so each fetch reads at most 8 texels and both rasterizers read the
// mask at the level of detail of the gradients.
TEST_F(VisibilityTest, ATexturedMaskOnSmallTrianglesReadsTheGradientsLevelOfDetailOnBothRasterizers) {
  Scene scene = maskedSphere(true);
  for (int size : {16, 64}) {
    SCOPED_TRACE(size);
    Visibility compute = drawVisibility(scene, VisibilityRasterizer::compute, size);
    Visibility hardware = drawVisibility(scene, VisibilityRasterizer::hardware, size);
    size_t covered = 0, differ = 0;
    for (size_t p = 0; p < hardware.depth.size(); ++p) {
      covered += hardware.depth[p] > 0.0f;
      differ += (hardware.depth[p] > 0.0f) != (compute.depth[p] > 0.0f);
    }
    EXPECT_GT(covered, hardware.depth.size() / 10);
    // The hardware's level of detail comes from a 2x2 quad's differences, the compute rasterizer's from the
    // triangle's own plane one pixel on: where they pick different levels of the 4-texel cells' mask, a pixel on a
    // cell's edge may flip (none does on llvmpipe; with its unbounded anisotropic filter 16 of 133 at 16x16 and 45
    // of 1,984 at 64x64 did).
    EXPECT_LE(differ, std::max<size_t>(2, covered / 100));
  }
}

// The drivers whose anisotropic filter is bounded: every one but llvmpipe before Mesa 25.1 (which rewrote it).
TEST(GlInfo, AnisotropicFilteringIsUsedExceptOnLlvmpipeBeforeMesa25_1) {
  EXPECT_FALSE(anisotropicFilteringBounded("llvmpipe (LLVM 15.0.6, 256 bits)", "4.5 (Core Profile) Mesa 22.3.6"));
  EXPECT_FALSE(anisotropicFilteringBounded("llvmpipe (LLVM 17.0.6, 256 bits)", "4.5 (Core Profile) Mesa 24.2.8"));
  EXPECT_FALSE(anisotropicFilteringBounded("llvmpipe (LLVM 19.1.7, 256 bits)", "4.5 (Core Profile) Mesa 25.0.7"));
  EXPECT_FALSE(anisotropicFilteringBounded("llvmpipe (LLVM 19.1.7, 256 bits)", "4.5 (Core Profile)"));
  EXPECT_TRUE(anisotropicFilteringBounded("llvmpipe (LLVM 19.1.7, 256 bits)", "4.5 (Core Profile) Mesa 25.1.9"));
  EXPECT_TRUE(anisotropicFilteringBounded("llvmpipe (LLVM 20.1.2, 256 bits)", "4.5 (Core Profile) Mesa 26.0.1"));
  EXPECT_TRUE(anisotropicFilteringBounded("NVIDIA H100 80GB HBM3/PCIe/SSE2", "4.6.0 NVIDIA 580.178.04"));
  EXPECT_TRUE(anisotropicFilteringBounded("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)",
                                          "4.6 (Core Profile) Mesa 22.3.6"));
}

// A file without a camera is framed from a three-quarter view above (render/camera.h): a square lying in the XZ
// plane, edge-on from the old framing along -Z (a line of pixels at most), covers a good part of the image. The
// square's projection from 30 degrees above, fitted in the view, covers about a fifth of it.
TEST_F(VisibilityTest, AModelLyingInTheXzPlaneIsFramedFromAbove) {
  test::SceneBuilder b;
  Material white;
  b.addQuad({0, 0, 0}, {0, 0, 1}, {1, 0, 0}, b.addMaterial(white));  // faces +Y
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 3.0f;
  b.addLight(sun, {0, 2, 0}, {0, -1, 0});
  Scene scene = b.build();
  Settings settings;
  applySetting(settings, "voxel.enabled=false");
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, -1, 1.0f), 48, 48);
  ImageRGBA32F image = renderer.readHdr();
  int lit = 0;
  for (size_t i = 0; i < image.pixels.size(); i += 4) lit += image.pixels[i] > 0.1f ? 1 : 0;
  EXPECT_GT(lit, 48 * 48 / 8) << "of " << 48 * 48 << " pixels";
}

}  // namespace
}  // namespace lucent
