// voxel.storage = bricks against dense storage: the same voxels, so the same image, in every pass that reads or
// writes the full-resolution volumes (both voxelizers, with and without exact coverage, gather and scatter
// injection, emission, fixed bounces and feedback, the mip filter, thin walls, forward shading's cones, the voxel
// debug views), and after a node moves into bricks it did not occupy; with no voxel write that finds no brick, in
// less memory.
#include <sys/wait.h>

#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <regex>

#include "core/file.h"

#include "gpu_test.h"
#include "render/camera.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "voxel/voxel_volume.h"

namespace lucent {
namespace {

class VoxelBricksTest : public test::GpuTest {};

struct Rendered {
  ImageRGBA32F image;
  size_t volumeBytes = 0;  // the full-resolution volumes and the page table
  uint32_t unbricked = 0;  // voxel writes that found no brick
};

size_t volumeBytes(const Renderer& renderer) {
  size_t bytes = 0;
  for (const MemoryEntry& e : renderer.memory())
    for (const char* what : {"voxel albedo", "voxel normal", "voxel emission", "voxel visibility", "voxel radiance",
                             "voxel bounce light", "voxel page table"})
      if (e.resource.rfind(what, 0) == 0) bytes += e.bytes;
  return bytes;
}

Rendered finish(Renderer& renderer) {
  Rendered out{renderer.readHdr(), volumeBytes(renderer), 0};
  gpu::VoxelStats stats{};
  glGetNamedBufferSubData(renderer.voxels()->stats.get(), 0, sizeof(stats), &stats);
  out.unbricked = stats.counters.y;
  return out;
}

Rendered render(const Scene& scene, Settings settings, const char* storage) {
  applySetting(settings, std::string("voxel.storage=") + storage);
  Renderer renderer(scene, settings);
  CameraView view = sceneCamera(scene, scene.cameraNodes.empty() ? -1 : 0, 1.0f);
  renderer.render(view, 48, 48);
  return finish(renderer);
}

TEST_F(VoxelBricksTest, BrickStorageRendersTheDenseImageInEveryPassThatUsesTheVolumes) {
  // The image must be the same bit for bit: the voxels hold the same values, only where they lie changes. Two dense
  // renders agree bit for bit on llvmpipe with the rasterizer. The compute voxelizer's do not: which voxels a work
  // group's shared slots hold depends on its threads' order, and a write that finds no free slot merges on its own,
  // so the moving averages round differently from run to run (two dense renders differ in up to ~1 % of the channel
  // values, by at most 1.5e-5 of the brightest); there the bound is ten times that.
  struct Case {
    const char* asset;
    std::vector<const char*> settings;
    double tolerance = 0.0;  // of the brightest channel value
  };
  const std::vector<Case> cases = {
      {"cornell_box", {}},
      {"cornell_box", {"voxel.voxelizer=compute"}, 1.5e-4},
      {"cornell_box", {"voxel.exactCoverage=false"}},
      {"cornell_box", {"voxel.conservative=off"}},
      {"cornell_box", {"render.debugView=voxel-albedo"}},
      {"cornell_box", {"render.debugView=voxel-radiance"}},
      {"cornell_box", {"voxel.feedback=true"}},
      {"cornell_box", {"voxel.mipFilter=gaussian"}},
      {"cornell_box", {"render.shading=forward"}},
      {"furnace_box", {}},
      {"glossy_floor_cubes", {}},
      {"open_plane_dome", {}},
      {"sunlit_courtyard", {"voxel.injection=shadow-map-scatter"}},
      {"two_room_leak_2vox", {"voxel.thinWalls=true"}},
  };
  for (const Case& c : cases) {
    std::string trace = c.asset;
    for (const char* s : c.settings) trace += std::string(" ") + s;
    SCOPED_TRACE(trace);
    Scene scene = loadGltf(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets" / (std::string(c.asset) + ".gltf"));
    Settings settings;
    // One frame of every volume pass: fixed bounces (the second gathers through the attribute volumes) instead of
    // the feedback's frames.
    for (const char* s : {"voxel.resolution=32", "voxel.feedback=false", "voxel.bounces=2"}) applySetting(settings, s);
    for (const char* s : c.settings) applySetting(settings, s);
    Rendered dense = render(scene, settings, "dense"), bricks = render(scene, settings, "bricks");
    EXPECT_EQ(bricks.unbricked, 0u);
    EXPECT_EQ(dense.unbricked, 0u);
    ASSERT_EQ(bricks.image.pixels.size(), dense.image.pixels.size());
    size_t differ = 0;
    double sumDiff = 0, sum = 0, maxDiff = 0, maxValue = 0;
    for (size_t i = 0; i < dense.image.pixels.size(); ++i) {
      double d = std::abs(static_cast<double>(bricks.image.pixels[i]) - dense.image.pixels[i]);
      differ += d != 0.0;
      sumDiff += d, sum += std::abs(dense.image.pixels[i]);
      maxDiff = std::max(maxDiff, d), maxValue = std::max(maxValue, static_cast<double>(dense.image.pixels[i]));
    }
    if (c.tolerance == 0.0)
      EXPECT_EQ(differ, 0u) << "of " << dense.image.pixels.size() << " channel values";
    else
      EXPECT_LE(maxDiff, c.tolerance * maxValue) << differ << " channel values differ, mean " << sumDiff / sum;
    EXPECT_LT(bricks.volumeBytes, dense.volumeBytes);
    std::printf("%-50s full-resolution volumes %8.3f MiB dense, %8.3f MiB bricks (%.1f %%)\n", trace.c_str(),
                static_cast<double>(dense.volumeBytes) / (1 << 20), static_cast<double>(bricks.volumeBytes) / (1 << 20),
                100.0 * static_cast<double>(bricks.volumeBytes) / static_cast<double>(dense.volumeBytes));
  }
}

TEST_F(VoxelBricksTest, ANodeMovingIntoEmptyBricksGetsThemAndTheImageFollowsTheDenseOne) {
  // A room with a dynamic block in one corner. The block moves into bricks nothing occupied: a small move that fits
  // the room a scene with dynamic nodes gets in its pool (a quarter more: bricks appended, a partial voxelization),
  // then grows to 1.4 m across in the room's middle, which outgrows it (the pool laid out again, a full
  // voxelization). After each, the image equals a dense renderer's that saw the same moves: bit for bit but for a
  // few values one half-float step apart after the growth. Those come from the specular cones: five values of the
  // indirect-specular view differ by one step at 4e-4 (the pool's texel coordinates are not the dense volume's, and
  // the filter's weights round from them), which weighting that light by Schlick's F at N.V hid in the final image
  // and its directional albedo now shows in one value (5.17368e-05 against 5.17964e-05).
  test::SceneBuilder b;
  Material grey, red;
  grey.metallic = red.metallic = 0.0f;
  red.baseColorFactor = glm::vec4(0.9f, 0.1f, 0.1f, 1.0f);
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 3.0f;
  b.addLight(sun, glm::vec3(0.0f), glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f)));
  b.addBox(glm::vec3(-1.0f), glm::vec3(1.0f), true, b.addMaterial(grey));
  size_t first = b.scene.nodes.size();
  b.addBox(glm::vec3(-0.9f), glm::vec3(-0.7f), false, b.addMaterial(red));
  std::vector<int> dynamic;
  for (size_t i = first; i < b.scene.nodes.size(); ++i) {
    b.scene.nodes[i].dynamic = true;
    dynamic.push_back(static_cast<int>(i));
  }
  b.addCamera(Camera{}, glm::vec3(0.2f, 0.1f, 0.95f), glm::vec3(0.0f));
  Scene scene = b.build();
  Settings settings;
  for (const char* s : {"voxel.resolution=64", "voxel.feedback=false", "voxel.bounces=2"}) applySetting(settings, s);
  Settings denseSettings = settings, brickSettings = settings;
  applySetting(brickSettings, "voxel.storage=bricks");
  Renderer dense(scene, denseSettings), bricks(scene, brickSettings);
  CameraView view = sceneCamera(scene, 0, 1.0f);
  dense.render(view, 48, 48);
  bricks.render(view, 48, 48);
  uint32_t roomBricks = bricks.voxels()->bricks.count;
  const glm::mat4 moves[2] = {
      glm::translate(glm::mat4(1.0f), glm::vec3(0.3f, 0.0f, 0.0f)),
      glm::scale(glm::mat4(1.0f), glm::vec3(7.0f)) * glm::translate(glm::mat4(1.0f), glm::vec3(0.8f))};
  for (int move = 0; move < 2; ++move) {
    SCOPED_TRACE(move);
    uint64_t growths = bricks.voxels()->bricks.growths;
    uint64_t full = bricks.voxels()->counters.voxelizations;
    for (int node : dynamic) {
      dense.setNodeWorld(node, moves[move]);
      bricks.setNodeWorld(node, moves[move]);
    }
    dense.render(view, 48, 48);
    bricks.render(view, 48, 48);
    const VoxelVolume& v = *bricks.voxels();
    EXPECT_GT(v.bricks.count, roomBricks);
    if (move == 0) {
      EXPECT_EQ(v.bricks.growths, growths) << "a few bricks fit the pool's room";
      EXPECT_EQ(v.counters.voxelizations, full) << "and only the moved block's box is voxelized";
    } else {
      EXPECT_EQ(v.bricks.growths, growths + 1) << "the far corner's bricks outgrow the pool";
      EXPECT_EQ(v.counters.voxelizations, full + 1) << "which is made again, with everything in it";
    }
    Rendered a = finish(dense), c = finish(bricks);
    EXPECT_EQ(c.unbricked, 0u);
    size_t differ = 0, apart = 0;
    for (size_t i = 0; i < a.image.pixels.size(); ++i) {
      float x = a.image.pixels[i], y = c.image.pixels[i];
      differ += x != y;
      // One step of the HDR target's half floats: 2^-10 relative, 2^-24 among the subnormals.
      apart += std::abs(x - y) > std::max(std::abs(x), std::abs(y)) * 0x1p-10f + 0x1p-24f;
    }
    EXPECT_EQ(apart, 0u);
    EXPECT_LE(differ, 4u) << "of " << a.image.pixels.size();
  }
}

TEST_F(VoxelBricksTest, InfoPrintsTheBricksAndMemoryTheRendererAllocates) {
  // `lucent info SCENE` reports, without rendering, what brick storage would take; a renderer with the same settings
  // must occupy as many bricks and allocate that much for the volumes it names (its pools, page tables and the
  // directional levels above the pools; the brick lists and statistics buffers are not in the figure).
  const std::string asset = std::string(LUCENT_SOURCE_DIR) + "/assets/sunlit_courtyard.gltf";
  auto dir = test::outputDir("voxel_bricks_info");
  std::string command = std::string(LUCENT_COMMAND) + " info " + asset + " --set voxel.resolution=64 > " +
                        (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 0) << readFile(dir / "stderr.txt");
  std::string out = readFile(dir / "stdout.txt");
  std::smatch total, occupied;
  ASSERT_TRUE(std::regex_search(out, total, std::regex(R"(\n  bricks +([0-9.]+) = )"))) << out;
  ASSERT_TRUE(std::regex_search(out, occupied, std::regex(R"(occupied: ([0-9]+) of ([0-9]+))"))) << out;

  Settings settings;
  for (const char* s : {"voxel.resolution=64", "voxel.storage=bricks"}) applySetting(settings, s);
  Scene scene = loadGltf(asset);
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, 1.0f), 16, 16);
  EXPECT_EQ(std::stoul(occupied[1].str()), renderer.voxels()->bricks.count);
  EXPECT_EQ(std::stoul(occupied[2].str()), renderer.voxels()->bricks.brickCount());
  size_t bytes = 0;
  for (const MemoryEntry& e : renderer.memory())
    for (const char* what : {"voxel albedo", "voxel normal", "voxel emission", "voxel radiance", "voxel bounce light",
                             "voxel page table", "voxel directional"})
      if (e.resource.rfind(what, 0) == 0 && e.resource.find("brick list") == std::string::npos) bytes += e.bytes;
  EXPECT_NEAR(std::stod(total[1].str()), static_cast<double>(bytes) / (1 << 20), 0.001);  // printed to 0.001 MiB
}

}  // namespace
}  // namespace lucent
