// Light culling against brute force, for every path: tiled deferred (one pass), Forward+ (tiles from the light
// grid), clustered deferred and clustered forward, with both ways of assigning lights to the grid. Every light that
// reaches a pixel (checked on the CPU from the depth buffer, in double precision) is in the pixel's tile or cluster
// list, and each path's image equals brute-force shading on the same path (deferred or forward), across tile and
// cluster sizes, overflowing capacities, odd viewport sizes and the edge cases lights and cameras can take.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "glsl/shared/light_grid.h"
#include "gpu_test.h"
#include "passes/lighting.h"
#include "render/light_grid.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class LightCullingTest : public test::GpuTest {};

// A culling path: its settings on top of the test's, and the brute-force path its image must equal.
struct CullingPath {
  std::string name;
  std::vector<std::string> settings;
  bool forward = false;
};

const std::vector<CullingPath> kPaths = {
    {"tiled-deferred", {"lights.culling=tiled"}},
    {"forward-plus-binned", {"lights.culling=tiled", "render.shading=forward"}, true},
    {"forward-plus-brute", {"lights.culling=tiled", "render.shading=forward", "lights.assignment=brute-force"}, true},
    {"clustered-deferred-binned", {"lights.culling=clustered"}},
    {"clustered-deferred-brute", {"lights.culling=clustered", "lights.assignment=brute-force"}},
    {"clustered-forward", {"lights.culling=clustered", "render.shading=forward"}, true},
};

Settings withPath(Settings s, const CullingPath& path) {
  for (const std::string& assignment : path.settings) applySetting(s, assignment);
  return s;
}

// Brute force on the same shading path (forward and deferred differ by the G-buffer's quantization).
Settings bruteForceFor(Settings s, const CullingPath& path) {
  applySetting(s, "lights.culling=brute-force");
  if (path.forward) applySetting(s, "render.shading=forward");
  return s;
}

Settings manyLights(int count, float range, const std::string& culling) {
  Settings s;
  applySetting(s, "voxel.enabled=false");
  applySetting(s, "shadow.enabled=false");
  applySetting(s, "lights.randomCount=" + std::to_string(count));
  applySetting(s, "lights.randomRange=" + std::to_string(range));
  applySetting(s, "lights.culling=" + culling);
  return s;
}

ImageRGBA32F render(const Scene& scene, const Settings& settings, int width, int height, int camera = 0) {
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, camera, static_cast<float>(width) / static_cast<float>(height)), width, height);
  return renderer.readHdr();
}

// The two images agree within half-float rounding: the sums run over the same lights in another order, and each
// pixel is stored as RGBA16F (relative step 2^-10 at most, plus one step of the sum's last term).
void expectSameImage(const ImageRGBA32F& a, const ImageRGBA32F& b) {
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  int bad = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) {
    float tolerance = 2.0f * std::abs(a.pixels[i]) / 1024.0f + 1e-4f;
    if (std::abs(a.pixels[i] - b.pixels[i]) > tolerance && bad++ < 5)
      ADD_FAILURE() << "value " << i << ": " << a.pixels[i] << " vs " << b.pixels[i];
  }
  EXPECT_EQ(bad, 0);
}

// Calls fn(x, y, world) for every pixel with a surface (depth in GL's order, row 0 at the bottom), the surface
// point reconstructed in double precision.
template <class Fn>
void forEachSurfacePixel(const CameraView& view, const std::vector<float>& depth, int width, int height, Fn fn) {
  glm::dmat4 inverseViewProjection = glm::inverse(glm::dmat4(view.projection) * glm::dmat4(view.view));
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double d = depth[static_cast<size_t>(y) * width + x];
      if (d <= 0.0) continue;
      glm::dvec4 p =
          inverseViewProjection * glm::dvec4((x + 0.5) / width * 2.0 - 1.0, (y + 0.5) / height * 2.0 - 1.0, d, 1.0);
      fn(x, y, glm::dvec3(p) / p.w);
    }
}

TEST_F(LightCullingTest, EveryLightThatReachesAPixelIsInItsTileList) {
  Scene scene = loadDefaultScene();
  const int width = 150, height = 100;  // not multiples of the tile sizes
  for (int tile : {8, 16, 32}) {
    SCOPED_TRACE(tile);
    Settings settings = manyLights(1500, 0.2f, "tiled");
    applySetting(settings, "lights.tileSize=" + std::to_string(tile));
    applySetting(settings, "lights.tileCapacity=64");  // several rounds per tile: the export spans them all
    Renderer renderer(scene, settings);
    CameraView view = sceneCamera(scene, 0, static_cast<float>(width) / height);
    renderer.lightingPass().exportTileLists(true);
    renderer.render(view, width, height);
    std::vector<uint32_t> lists = renderer.lightingPass().tileLists();
    std::vector<float> depth = renderer.readDepth();
    const auto& lights = renderer.gpuLights();
    int tilesX = (width + tile - 1) / tile;
    size_t stride = lights.size() + 1, checked = 0, missing = 0;
    forEachSurfacePixel(view, depth, width, height, [&](int x, int y, glm::dvec3 world) {
      size_t tileBase = static_cast<size_t>((y / tile) * tilesX + x / tile) * stride;
      uint32_t count = lists[tileBase];
      ASSERT_LE(count, lights.size());  // leaves this pixel only
      for (size_t i = 0; i < lights.size(); ++i) {
        double range = lights[i].positionRange.w;
        double distance = glm::length(world - glm::dvec3(lights[i].positionRange));
        // Lights within 1e-4 of their range of the surface reach it by less than float precision: skipped.
        if (range > 0.0 && distance > range * (1.0 - 1e-4)) continue;
        ++checked;
        bool listed = false;
        for (uint32_t k = 0; k < count && !listed; ++k) listed = lists[tileBase + 1 + k] == i;
        missing += !listed;
      }
    });
    EXPECT_GT(checked, 1000u);
    EXPECT_EQ(missing, 0u) << "of " << checked << " (pixel, light) pairs";
  }
}

TEST_F(LightCullingTest, TiledShadingEqualsBruteForce) {
  Scene scene = loadDefaultScene();
  ImageRGBA32F reference = render(scene, manyLights(1200, 0.25f, "brute-force"), 150, 100);
  for (int tile : {8, 16, 32}) {
    SCOPED_TRACE(tile);
    Settings settings = manyLights(1200, 0.25f, "tiled");
    applySetting(settings, "lights.tileSize=" + std::to_string(tile));
    expectSameImage(render(scene, settings, 150, 100), reference);
  }
}

TEST_F(LightCullingTest, DepthMaskRejectsLightsBetweenSurfacesAndChangesNoPixel) {
  // Small lights (8 cm) in the Cornell box: in tiles that span a block's edge and the back wall, many lights lie
  // in the empty depth between them; the 2.5D mask drops them from the lists, and the image stays brute force's.
  Scene scene = loadDefaultScene();
  ImageRGBA32F reference = render(scene, manyLights(4000, 0.08f, "brute-force"), 150, 100);
  gpu::LightCullStats stats[2];
  for (int mask = 0; mask < 2; ++mask) {
    Settings settings = manyLights(4000, 0.08f, "tiled");
    applySetting(settings, std::string("lights.depthMask=") + (mask ? "true" : "false"));
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.5f), 150, 100);
    stats[mask] = renderer.lightingPass().stats();
    expectSameImage(renderer.readHdr(), reference);
  }
  EXPECT_LT(stats[1].counters.y, stats[0].counters.y);
}

TEST_F(LightCullingTest, BoxTestAndDepthReductionChangeNoPixel) {
  // The box test only removes lights whose sphere misses the tile's frustum slab (false positives of the plane
  // tests), and the reduction computes the same depth range as the atomics: the lists shrink or stay, the image
  // stays the brute-force image.
  Scene scene = loadDefaultScene();
  ImageRGBA32F reference = render(scene, manyLights(1500, 0.3f, "brute-force"), 150, 100);
  auto statsFor = [&](bool box, bool reduction, ImageRGBA32F* image) {
    Settings settings = manyLights(1500, 0.3f, "tiled");
    applySetting(settings, std::string("lights.boxTest=") + (box ? "true" : "false"));
    applySetting(settings, std::string("lights.depthReduction=") + (reduction ? "true" : "false"));
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.5f), 150, 100);
    *image = renderer.readHdr();
    return renderer.lightingPass().stats();
  };
  ImageRGBA32F planes, box, reduced;
  gpu::LightCullStats withoutBox = statsFor(false, false, &planes);
  gpu::LightCullStats withBox = statsFor(true, false, &box);
  gpu::LightCullStats withReduction = statsFor(true, true, &reduced);
  EXPECT_LT(withBox.counters.y, withoutBox.counters.y);  // fewer list entries
  EXPECT_EQ(withReduction.counters.y, withBox.counters.y);
  EXPECT_EQ(withReduction.counters.z, withBox.counters.z);
  expectSameImage(planes, reference);
  expectSameImage(box, reference);
  expectSameImage(reduced, reference);
}

TEST_F(LightCullingTest, TilesWithMoreLightsThanTheCapacityTakeMoreRoundsAndDropNone) {
  Scene scene = loadDefaultScene();
  Settings settings = manyLights(1200, 0.4f, "tiled");
  applySetting(settings, "lights.tileCapacity=16");
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, 1.5f), 150, 100);
  gpu::LightCullStats stats = renderer.lightingPass().stats();
  EXPECT_GT(stats.counters.x, 0u) << "no tile exceeded the capacity: the test does not test it";
  EXPECT_GT(stats.counters.z, 16u);
  expectSameImage(renderer.readHdr(), render(scene, manyLights(1200, 0.4f, "brute-force"), 150, 100));
}

TEST_F(LightCullingTest, RangesZeroAndHugeAndAnOddViewport) {
  Scene scene = loadDefaultScene();
  // Range 0 is glTF's "infinite": no sphere to cull with, every tile keeps the light.
  for (float range : {0.0f, 1e4f}) {
    SCOPED_TRACE(range);
    ImageRGBA32F bruteForce = render(scene, manyLights(40, range, "brute-force"), 96, 64);
    for (bool forced : {false, true}) {
      Renderer renderer(scene, manyLights(40, range, "tiled"));
      renderer.lightingPass().tileEveryFrame(forced);
      renderer.render(sceneCamera(scene, 0, 96.0f / 64.0f), 96, 64);
      EXPECT_TRUE(renderer.lightingPass().tiledLastFrame());  // the Cornell box's own light has a range
      expectSameImage(renderer.readHdr(), bruteForce);
    }
  }
  expectSameImage(render(scene, manyLights(300, 0.2f, "tiled"), 1366, 768),
                  render(scene, manyLights(300, 0.2f, "brute-force"), 1366, 768));
}

// A floor seen from a camera with a 1e-3 near and 1e5 far plane, lit by lights behind the camera, straddling the near
// plane, around the camera, and spots of 0.1 and 89.9 degrees.
Scene extremesScene() {
  test::SceneBuilder b;
  Material grey;
  grey.metallic = 0.0f;
  int m = b.addMaterial(grey);
  b.addQuad({0, 0, 0}, {2, 0, 0}, {0, 0, -2}, m);  // a floor, facing up
  Camera camera;
  camera.yfov = 1.0f;
  camera.znear = 1e-3f;
  camera.zfar = 1e5f;
  const glm::vec3 eye(0, 1, 2);
  b.addCamera(camera, eye, {0, 0, 0});
  glm::vec3 forward = glm::normalize(glm::vec3(0) - eye);
  Light point;
  point.type = LightType::point;
  point.intensity = 2.0f;
  point.range = 1.5f;
  b.addLight(point, eye - forward * 0.5f, {0, -1, 0});   // behind the camera, its sphere reaching past it
  b.addLight(point, eye + forward * 1e-3f, {0, -1, 0});  // straddling the near plane
  Light around = point;
  around.range = 3.0f;
  b.addLight(around, eye + glm::vec3(0.1f, 0, 0), {0, -1, 0});  // the camera inside its sphere
  Light spot;
  spot.type = LightType::spot;
  spot.intensity = 5.0f;
  spot.range = 3.0f;
  spot.innerConeAngle = 0.0f;
  spot.outerConeAngle = glm::radians(0.1f);
  b.addLight(spot, {0.5f, 1.0f, -0.5f}, {0, -1, 0});
  spot.innerConeAngle = glm::radians(89.0f);
  spot.outerConeAngle = glm::radians(89.9f);
  b.addLight(spot, {-0.5f, 0.5f, -0.5f}, {0, -1, 0});
  return b.build();
}

TEST_F(LightCullingTest, LightsBehindTheCameraAcrossTheNearPlaneAroundTheCameraAndExtremeSpots) {
  Scene scene = extremesScene();
  Settings tiled, brute;
  for (Settings* s : {&tiled, &brute}) {
    applySetting(*s, "voxel.enabled=false");
    applySetting(*s, "shadow.enabled=false");
  }
  applySetting(brute, "lights.culling=brute-force");
  ImageRGBA32F reference = render(scene, brute, 120, 80);
  float brightest = 0.0f;
  for (float v : reference.pixels) brightest = std::max(brightest, v);
  EXPECT_GT(brightest, 1.0f);  // the lights do light the floor
  expectSameImage(render(scene, tiled, 120, 80), reference);
}

TEST_F(LightCullingTest, AnAllSkyFrameKeepsNoLights) {
  Scene scene = loadDefaultScene();  // the Cornell box, seen from its camera's position looking away from it
  Settings settings = manyLights(500, 0.5f, "tiled");
  Renderer renderer(scene, settings);
  CameraView away = sceneCamera(scene, 0, 1.5f);
  away.view = glm::lookAt(away.position, away.position + glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
  renderer.render(away, 96, 64);
  gpu::LightCullStats stats = renderer.lightingPass().stats();
  EXPECT_EQ(stats.counters.w, 0u);  // no tile has a surface
  EXPECT_EQ(stats.counters.y, 0u);  // so no tile lists a light
  ImageRGBA32F image = renderer.readHdr();
  for (size_t i = 0; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i], 0.0f);  // the black background
}

TEST_F(LightCullingTest, HeatMapShowsTheTileCounts) {
  // With lights everywhere every surface tile lists some: no pixel of the surfaces is black in the light-count view
  // (with voxel GI on, so no other debug pass may overwrite it), and tiles past one round's capacity are white.
  Scene scene = loadDefaultScene();
  Settings settings = manyLights(3000, 0.25f, "tiled");
  applySetting(settings, "voxel.enabled=true");
  applySetting(settings, "voxel.resolution=32");
  applySetting(settings, "render.debugView=light-count");
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, 1.0f), 64, 64);
  ImageRGBA32F image = renderer.readHdr();
  std::vector<float> depth = renderer.readDepth();
  int surfaces = 0, black = 0, white = 0;
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      if (depth[static_cast<size_t>(63 - y) * 64 + x] <= 0.0f) continue;  // readDepth is bottom-up, the image top-down
      const float* p = &image.pixels[(static_cast<size_t>(y) * 64 + x) * 4];
      ++surfaces;
      black += p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f;
      white += p[0] == 1.0f && p[1] == 1.0f && p[2] == 1.0f;
    }
  EXPECT_GT(surfaces, 1000);
  EXPECT_EQ(black, 0);
  EXPECT_EQ(white > 0, renderer.lightingPass().stats().counters.x > 0);
}

// A frame whose lights all reach every pixel (suns, range 0) skips tiled culling, which could reject none: the
// same image as brute force (and as tiling anyway, through the test hook); one bounded light brings culling back.
TEST_F(LightCullingTest, FramesWithoutBoundedLightsSkipTiledCulling) {
  test::SceneBuilder b;
  Material grey;
  grey.metallic = 0.0f;
  b.addQuad({0, 0, 0}, {2, 0, 0}, {0, 0, -2}, b.addMaterial(grey));
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 2.0f;
  b.addLight(sun, {0, 3, 0}, glm::normalize(glm::vec3(0.2f, -1.0f, -0.3f)));
  Light lamp;
  lamp.type = LightType::point;
  lamp.intensity = 3.0f;
  lamp.range = 0.0f;  // infinite
  b.addLight(lamp, {0.5f, 1.0f, 0.0f}, {0, -1, 0});
  Camera camera;
  camera.yfov = 1.0f;
  b.addCamera(camera, {0, 2, 3}, {0, 0, 0});
  Scene scene = b.build();
  ImageRGBA32F bruteForce = render(scene, manyLights(0, 1.0f, "brute-force"), 64, 48);
  for (bool forced : {false, true}) {
    Renderer renderer(scene, manyLights(0, 1.0f, "tiled"));
    renderer.lightingPass().tileEveryFrame(forced);
    renderer.render(sceneCamera(scene, 0, 64.0f / 48.0f), 64, 48);
    EXPECT_EQ(renderer.lightingPass().tiledLastFrame(), forced);
    expectSameImage(renderer.readHdr(), bruteForce);
  }
  Renderer bounded(scene, manyLights(5, 0.5f, "tiled"));
  bounded.render(sceneCamera(scene, 0, 64.0f / 48.0f), 64, 48);
  EXPECT_TRUE(bounded.lightingPass().tiledLastFrame());
}

TEST_F(LightCullingTest, NoLights) {
  test::SceneBuilder b;
  Material grey;
  b.addQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, b.addMaterial(grey));
  Scene scene = b.build();
  Settings settings;
  applySetting(settings, "voxel.enabled=false");
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, -1, 1.0f), 40, 40);
  EXPECT_EQ(renderer.lightingPass().stats().counters.y, 0u);
  for (float v : renderer.readHdr().pixels) EXPECT_TRUE(std::isfinite(v));
}

// --- The light grid: Forward+ tiles and clusters -------------------------------------------------------------

// Every (pixel, light) pair where the light reaches the pixel's surface point has the light in the pixel's cell
// list, unless that list did not fit the pool (then the cell is shaded with every light, which the shading tests
// check). The cell comes from glsl/shared/light_grid.h, the same arithmetic the shaders use; clusters are widened
// by 1e-3 in depth, so a pixel that float rounding puts in the neighbouring slice is in both. largeLights (if
// given) gets how many lights binned assignment gave a work group each (more candidate cells than the shared pass
// takes).
void expectListsHoldReachingLights(const Scene& scene, const Settings& settings, int width, int height,
                                   size_t minimumPairs, uint32_t* largeLights = nullptr) {
  Renderer renderer(scene, settings);
  CameraView view = sceneCamera(scene, 0, static_cast<float>(width) / static_cast<float>(height));
  renderer.render(view, width, height);
  const LightGrid& grid = renderer.lightGrid();
  std::vector<glm::uvec4> headers = grid.headers();
  std::vector<uint32_t> lists = grid.lists();
  std::vector<float> depth = renderer.readDepth();
  ASSERT_EQ(depth.size(), static_cast<size_t>(width) * height);
  const auto& lights = renderer.gpuLights();
  const gpu::LightGridUniforms& u = grid.uniforms();
  size_t checked = 0, missing = 0, overflowed = 0;
  forEachSurfacePixel(view, depth, width, height, [&](int x, int y, glm::dvec3 world) {
    float distanceAlong = static_cast<float>(-(glm::dmat4(view.view) * glm::dvec4(world, 1.0)).z);
    uint32_t cell =
        gpu::lightGridCell(static_cast<uint32_t>(x), static_cast<uint32_t>(y), distanceAlong, u.cells, u.depth);
    ASSERT_LT(cell, headers.size());  // leaves this pixel only
    glm::uvec4 h = headers[cell];
    bool fits = h.y <= u.options.x && h.x <= u.options.x - h.y;
    for (size_t i = 0; i < lights.size(); ++i) {
      double range = lights[i].positionRange.w;
      double distance = glm::length(world - glm::dvec3(lights[i].positionRange));
      if (range > 0.0 && distance > range * (1.0 - 1e-4)) continue;  // within float precision of the range
      ++checked;
      if (!fits) {
        ++overflowed;
        continue;
      }
      bool listed = false;
      for (uint32_t k = 0; k < h.y && !listed; ++k) listed = lists[h.x + k] == i;
      missing += !listed;
    }
  });
  EXPECT_GT(checked, minimumPairs);
  EXPECT_EQ(missing, 0u) << "of " << checked << " (pixel, light) pairs (" << overflowed << " in overflowed cells)";
  if (largeLights) *largeLights = grid.largeLightCount();
}

TEST_F(LightCullingTest, ForwardPlusTileListsHoldEveryLightThatReachesAPixel) {
  Scene scene = loadDefaultScene();
  for (const char* assignment : {"binned", "brute-force"})
    for (int tile : {8, 16, 32}) {
      SCOPED_TRACE(std::string(assignment) + " " + std::to_string(tile));
      Settings settings = manyLights(1500, 0.2f, "tiled");
      applySetting(settings, "render.shading=forward");
      applySetting(settings, std::string("lights.assignment=") + assignment);
      applySetting(settings, "lights.tileSize=" + std::to_string(tile));
      expectListsHoldReachingLights(scene, settings, 150, 100, 1000);
    }
}

TEST_F(LightCullingTest, ClusterListsHoldEveryLightThatReachesAPixel) {
  Scene scene = loadDefaultScene();
  uint32_t fewest = 1500, most = 0;  // binned: lights with a work group of their own, fewest and most of a config
  for (const char* assignment : {"binned", "brute-force"})
    for (int size : {16, 64})
      for (int slices : {1, 8, 32}) {
        SCOPED_TRACE(std::string(assignment) + " " + std::to_string(size) + "px " + std::to_string(slices));
        Settings settings = manyLights(1500, 0.2f, "clustered");
        applySetting(settings, std::string("lights.assignment=") + assignment);
        applySetting(settings, "lights.clusterTileSize=" + std::to_string(size));
        applySetting(settings, "lights.clusterSlices=" + std::to_string(slices));
        uint32_t large = 0;
        expectListsHoldReachingLights(scene, settings, 150, 100, 1000, &large);
        if (std::string(assignment) == "binned") fewest = std::min(fewest, large), most = std::max(most, large);
      }
  // Both of binned assignment's passes took lights (a config with 16 px clusters and 32 slices has lights of more
  // than 256 candidate cells; the 64 px tiles have none).
  EXPECT_EQ(fewest, 0u);
  EXPECT_GT(most, 0u);
  EXPECT_LT(most, 1500u);
}

TEST_F(LightCullingTest, ListsHoldEveryReachingLightWhateverTheGroupCellLimit) {
  // lights.groupCellLimit only moves lights between binned assignment's two passes (shared work groups, or a group
  // each): 0 gives every light with a candidate cell a group of its own, 1024 none here but the widest.
  Scene scene = loadDefaultScene();
  for (const char* culling : {"tiled", "clustered"})
    for (int limit : {0, 16, 1024}) {
      SCOPED_TRACE(std::string(culling) + " " + std::to_string(limit));
      Settings settings = manyLights(1500, 0.2f, culling);
      applySetting(settings, "render.shading=forward");
      applySetting(settings, "lights.clusterTileSize=16");
      applySetting(settings, "lights.groupCellLimit=" + std::to_string(limit));
      uint32_t large = 0;
      expectListsHoldReachingLights(scene, settings, 150, 100, 1000, &large);
      if (limit == 0) {
        EXPECT_GT(large, 1000u);  // most lights are on screen
      }
      if (limit == 16) {
        EXPECT_GT(large, 0u);
      }
    }
}

// Each path's image equals brute force on the same shading path (deferred or forward).
void expectPathsMatchBruteForce(const Scene& scene, const Settings& base, int width, int height,
                                const std::vector<CullingPath>& paths = kPaths) {
  ImageRGBA32F deferred = render(scene, bruteForceFor(base, kPaths[0]), width, height);
  ImageRGBA32F forward = render(scene, bruteForceFor(base, kPaths[1]), width, height);
  for (const CullingPath& path : paths) {
    SCOPED_TRACE(path.name);
    expectSameImage(render(scene, withPath(base, path), width, height), path.forward ? forward : deferred);
  }
}

TEST_F(LightCullingTest, EveryPathShadesLikeBruteForce) {
  expectPathsMatchBruteForce(loadDefaultScene(), manyLights(1200, 0.25f, "tiled"), 150, 100);
}

TEST_F(LightCullingTest, EveryPathHandlesRangesZeroAndHuge) {
  Scene scene = loadDefaultScene();
  for (float range : {0.0f, 1e4f}) {
    SCOPED_TRACE(range);
    expectPathsMatchBruteForce(scene, manyLights(40, range, "tiled"), 96, 64);
  }
}

TEST_F(LightCullingTest, GridPathsAtAnOddViewport) {
  expectPathsMatchBruteForce(loadDefaultScene(), manyLights(300, 0.2f, "tiled"), 1366, 768, {kPaths[1], kPaths[3]});
}

TEST_F(LightCullingTest, GridListsThatOverflowThePoolShadeWithEveryLight) {
  // 1200 lights of 40 cm want far more than 1024 entries: most cells do not fit, are counted, and shade with every
  // light; the image is still brute force's.
  Scene scene = loadDefaultScene();
  Settings base = manyLights(1200, 0.4f, "tiled");
  applySetting(base, "lights.listCapacity=1024");
  ImageRGBA32F deferred = render(scene, bruteForceFor(base, kPaths[0]), 150, 100);
  ImageRGBA32F forward = render(scene, bruteForceFor(base, kPaths[1]), 150, 100);
  for (const CullingPath& path : {kPaths[1], kPaths[3], kPaths[5]}) {
    SCOPED_TRACE(path.name);
    Renderer renderer(scene, withPath(base, path));
    renderer.render(sceneCamera(scene, 0, 1.5f), 150, 100);
    gpu::LightCullStats stats = renderer.lightCullStats();
    EXPECT_GT(stats.counters.x, 0u) << "no list overflowed: the test does not test it";
    EXPECT_GT(stats.counters.y, 1024u);
    expectSameImage(renderer.readHdr(), path.forward ? forward : deferred);
  }
}

TEST_F(LightCullingTest, EveryPathHandlesCamerasAndLightsAtTheExtremes) {
  Settings base;
  applySetting(base, "voxel.enabled=false");
  applySetting(base, "shadow.enabled=false");
  expectPathsMatchBruteForce(extremesScene(), base, 120, 80);
}

TEST_F(LightCullingTest, GridPathsGiveSkyAndEmptyCellsNoLights) {
  Scene scene = loadDefaultScene();
  for (const CullingPath& path : {kPaths[1], kPaths[3], kPaths[5]}) {
    SCOPED_TRACE(path.name);
    Renderer renderer(scene, withPath(manyLights(500, 0.5f, "tiled"), path));
    CameraView away = sceneCamera(scene, 0, 1.5f);
    away.view = glm::lookAt(away.position, away.position + glm::vec3(0, 0, 1), glm::vec3(0, 1, 0));
    renderer.render(away, 96, 64);
    gpu::LightCullStats stats = renderer.lightCullStats();
    EXPECT_EQ(stats.counters.w, 0u);  // no tile has a surface, no cluster is occupied (no blended materials here)
    EXPECT_EQ(stats.counters.y, 0u);
    ImageRGBA32F image = renderer.readHdr();
    for (size_t i = 0; i < image.pixels.size(); i += 4) ASSERT_EQ(image.pixels[i], 0.0f);
  }
}

TEST_F(LightCullingTest, GridPathsWithNoLights) {
  test::SceneBuilder b;
  Material grey;
  b.addQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, b.addMaterial(grey));
  Scene scene = b.build();
  for (const CullingPath& path : kPaths) {
    SCOPED_TRACE(path.name);
    Settings settings;
    applySetting(settings, "voxel.enabled=false");
    Renderer renderer(scene, withPath(settings, path));
    renderer.render(sceneCamera(scene, -1, 1.0f), 40, 40);
    EXPECT_EQ(renderer.lightCullStats().counters.y, 0u);
    for (float v : renderer.readHdr().pixels) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST_F(LightCullingTest, GridHeatMapHasNoBlackSurfaceWhereLightsAreEverywhere) {
  Scene scene = loadDefaultScene();
  for (const CullingPath& path : {kPaths[1], kPaths[3]}) {
    SCOPED_TRACE(path.name);
    Settings settings = withPath(manyLights(3000, 0.25f, "tiled"), path);
    applySetting(settings, "render.debugView=light-count");
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), 64, 64);
    ImageRGBA32F image = renderer.readHdr();
    std::vector<float> depth = renderer.readDepth();
    int surfaces = 0, black = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        if (depth[static_cast<size_t>(63 - y) * 64 + x] <= 0.0f) continue;
        const float* p = &image.pixels[(static_cast<size_t>(y) * 64 + x) * 4];
        ++surfaces;
        black += p[0] == 0.0f && p[1] == 0.0f && p[2] == 0.0f;
      }
    EXPECT_GT(surfaces, 1000);
    EXPECT_EQ(black, 0);
  }
}

TEST_F(LightCullingTest, ClustersPastAMillionCellsScanInChunks) {
  // 16 px clusters x 128 slices at 2560x832: 160 x 52 x 128 = 1,064,960 cells, 1040 blocks of the prefix sum, more
  // than its block-offset phase takes in one step (1024): the chunked carry must be right, or lists land on each
  // other. (Their bounds, 112 B a cell, stay inside llvmpipe's 128 MiB storage block.)
  Scene scene = loadDefaultScene();
  Settings base = manyLights(200, 0.3f, "clustered");
  applySetting(base, "lights.clusterTileSize=16");
  applySetting(base, "lights.clusterSlices=128");
  applySetting(base, "lights.clusterOccupancy=false");  // every cluster takes lights: the offsets span the pool
  Renderer renderer(scene, base);
  renderer.render(sceneCamera(scene, 0, 2560.0f / 832.0f), 2560, 832);
  EXPECT_GT(renderer.lightGrid().cellCount(), 1024u * 1024u);
  EXPECT_EQ(renderer.lightCullStats().counters.x, 0u);  // nothing overflowed: the lists below are all real
  ImageRGBA32F clustered = renderer.readHdr();
  applySetting(base, "lights.culling=brute-force");
  expectSameImage(clustered, render(scene, base, 2560, 832));
}

// The light lists' pool at a capacity the settings allow (up to 1 GiB) but past what one shader storage block may
// hold (llvmpipe: 128 MiB): refused before allocating, naming the setting. 4200 lights x 8 x 8 x 128 clusters ask
// for 34 M entries.
TEST_F(LightCullingTest, AListPoolPastTheStorageBlockLimitIsRefusedNamingItsSetting) {
  GLint64 block = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &block);
  ASSERT_LT(block, GLint64{4200} * 8 * 8 * 128 * 4) << "this GL's storage blocks hold the pool asked for";
  Scene scene = loadDefaultScene();
  Settings settings = manyLights(4200, 0.2f, "clustered");
  applySetting(settings, "lights.clusterTileSize=16");
  applySetting(settings, "lights.clusterSlices=128");
  applySetting(settings, "lights.listCapacity=" + std::to_string(block / 4 + 1024));
  try {
    render(scene, settings, 128, 128);
    ADD_FAILURE() << "a pool past the limit was allocated";
  } catch (const Error& error) {
    std::string message = error.what();
    EXPECT_NE(message.find("GL_MAX_SHADER_STORAGE_BLOCK_SIZE"), std::string::npos) << message;
    EXPECT_NE(message.find("lights.listCapacity"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace lucent
