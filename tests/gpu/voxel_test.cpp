// Voxel cone tracing against independent answers: a CPU reference voxelizer (exact triangle/box overlap), the
// atomic moving average against the true mean, anisotropic mips against a CPU integration, and cone tracing in
// scenes with analytic answers (closed box, open plane, emissive furnace, two sealed rooms).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <random>
#include <set>

#include "glsl/shared/bindings.h"
#include "gpu_test.h"
#include "passes/voxel_mip.h"
#include "render/frame_graph.h"
#include "render/renderer.h"
#include "scene/gltf_loader.h"
#include "shader/program.h"
#include "voxel/bricks.h"

namespace lucent {
namespace {

class VoxelTest : public test::GpuTest {};

// ---- CPU reference voxelizer: every voxel a triangle overlaps (triangleOverlapsBox, voxel/bricks.h) ----

using VoxelSet = std::set<std::array<int, 3>>;

VoxelSet referenceVoxels(const std::vector<std::array<glm::dvec3, 3>>& triangles, int resolution) {
  VoxelSet out;
  double size = 1.0 / resolution;
  for (const auto& t : triangles) {
    glm::dvec3 lo = glm::min(t[0], glm::min(t[1], t[2])), hi = glm::max(t[0], glm::max(t[1], t[2]));
    glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor(lo / size)) - 1, 0, resolution - 1);
    glm::ivec3 b = glm::clamp(glm::ivec3(glm::floor(hi / size)) + 1, 0, resolution - 1);
    for (int z = a.z; z <= b.z; ++z)
      for (int y = a.y; y <= b.y; ++y)
        for (int x = a.x; x <= b.x; ++x)
          if (triangleOverlapsBox((glm::dvec3(x, y, z) + 0.5) * size, glm::dvec3(0.5 * size), t[0], t[1], t[2]))
            out.insert({x, y, z});
  }
  return out;
}

std::vector<uint32_t> readVolume(const gl::Texture& texture) {
  const auto& d = texture.desc();
  std::vector<uint32_t> data(static_cast<size_t>(d.width) * d.height * d.depth);
  glGetTextureImage(texture.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, static_cast<GLsizei>(data.size() * 4),
                    data.data());
  return data;
}

// Voxelizes `triangles` (inside the unit cube) at `resolution` and returns the occupied voxels.
// conservative "compute": the compute voxelizer (always exact).
VoxelSet gpuVoxels(const std::vector<std::array<glm::dvec3, 3>>& triangles, int resolution, const char* conservative,
                   bool exact = false) {
  test::SceneBuilder b;
  Material white;
  int m = b.addMaterial(white);
  for (const auto& t : triangles) b.addTriangle(glm::vec3(t[0]), glm::vec3(t[1]), glm::vec3(t[2]), m);
  Scene scene = b.build();
  Settings settings;
  applySetting(settings, "voxel.resolution=" + std::to_string(resolution));
  applySetting(settings, "voxel.volumeSize=1");
  applySetting(settings, "voxel.volumeCenter=[0.5, 0.5, 0.5]");
  if (std::string(conservative) == "compute")
    applySetting(settings, "voxel.voxelizer=compute");
  else
    applySetting(settings, std::string("voxel.conservative=") + conservative);
  applySetting(settings, std::string("voxel.exactCoverage=") + (exact ? "true" : "false"));
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, -1, 1.0f), 8, 8);
  std::vector<uint32_t> albedo = readVolume(renderer.resources().texture(Res::voxelAlbedo));
  VoxelSet out;
  for (int z = 0; z < resolution; ++z)
    for (int y = 0; y < resolution; ++y)
      for (int x = 0; x < resolution; ++x)
        if (albedo[(static_cast<size_t>(z) * resolution + y) * resolution + x] >> 24) out.insert({x, y, z});
  return out;
}

std::vector<std::array<glm::dvec3, 3>> testTriangles(const std::string& kind, int resolution) {
  std::mt19937 random(kind == "random" ? 1 : kind == "subvoxel" ? 2 : kind == "sliver" ? 3 : 4);
  std::uniform_real_distribution<double> unit(0.1, 0.9);
  std::vector<std::array<glm::dvec3, 3>> out;
  double voxel = 1.0 / resolution;
  for (int i = 0; i < 40; ++i) {
    glm::dvec3 p(unit(random), unit(random), unit(random));
    glm::dvec3 d1(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    glm::dvec3 d2(unit(random) - 0.5, unit(random) - 0.5, unit(random) - 0.5);
    if (kind == "random") out.push_back({p, p + d1 * 0.4, p + d2 * 0.4});
    if (kind == "large" && i < 8)
      out.push_back({glm::dvec3(0.5) + d1 * 1.6, glm::dvec3(0.5) + d2 * 1.6, p});            // many columns
    if (kind == "subvoxel") out.push_back({p, p + d1 * 0.3 * voxel, p + d2 * 0.3 * voxel});  // far smaller than a voxel
    if (kind == "sliver") {
      glm::dvec3 along = glm::normalize(d1) * 12.0 * voxel;                   // 12 voxels long
      glm::dvec3 across = glm::normalize(glm::cross(d1, d2)) * 0.02 * voxel;  // 1/50 of a voxel wide
      out.push_back({p, p + along, p + along * 0.5 + across});
    }
  }
  return out;
}

bool isNeighbourOf(const std::array<int, 3>& v, const VoxelSet& set) {
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (set.count({v[0] + dx, v[1] + dy, v[2] + dz})) return true;
  return false;
}

TEST_F(VoxelTest, ConservativeVoxelizationCoversEveryReferenceVoxel) {
  const int resolution = 32;
  for (const char* kind : {"random", "subvoxel", "sliver"}) {
    SCOPED_TRACE(kind);
    auto triangles = testTriangles(kind, resolution);
    VoxelSet reference = referenceVoxels(triangles, resolution);
    VoxelSet gpu = gpuVoxels(triangles, resolution, "geometry-shader");
    size_t missing = 0, strayExtras = 0, extras = 0;
    for (const auto& v : reference) missing += !gpu.count(v);
    for (const auto& v : gpu)
      if (!reference.count(v)) ++extras, strayExtras += !isNeighbourOf(v, reference);
    EXPECT_EQ(missing, 0u) << "of " << reference.size() << " reference voxels";
    EXPECT_EQ(strayExtras, 0u) << "extra voxels that are not neighbours of reference voxels";
    RecordProperty(std::string(kind) + "_reference", static_cast<int>(reference.size()));
    RecordProperty(std::string(kind) + "_extra", static_cast<int>(extras));
  }
}

TEST_F(VoxelTest, ExactCoverageMarksExactlyTheReferenceVoxels) {
  // Exact coverage keeps, of the conservative candidates, only voxels that pass the same triangle/box test the CPU
  // reference uses (in float on the GPU, double here, with the GPU's box a hair wider): the sets must be equal. The
  // compute voxelizer tests the same candidates the same way; its large triangles (more than 256 candidate columns)
  // take its second pass.
  const int resolution = 32;
  for (const char* voxelizer : {"geometry-shader", "compute"})
    for (const char* kind : {"random", "subvoxel", "sliver", "large"}) {
      SCOPED_TRACE(std::string(voxelizer) + " " + kind);
      auto triangles = testTriangles(kind, resolution);
      VoxelSet reference = referenceVoxels(triangles, resolution);
      VoxelSet gpu = gpuVoxels(triangles, resolution, voxelizer, true);
      size_t missing = 0, extra = 0;
      for (const auto& v : reference) missing += !gpu.count(v);
      for (const auto& v : gpu) extra += !reference.count(v);
      EXPECT_EQ(missing, 0u) << "of " << reference.size();
      EXPECT_EQ(extra, 0u);
      if (std::string(kind) == "large") {
        EXPECT_GT(reference.size(), 8u * 256u);  // large triangles: many voxels each
      }
    }
}

TEST_F(VoxelTest, WithoutConservativeRasterizationSliversFallBetweenVoxels) {
  // The check above must be able to fail: plain rasterization misses most of a sliver's voxels.
  const int resolution = 32;
  auto triangles = testTriangles("sliver", resolution);
  VoxelSet reference = referenceVoxels(triangles, resolution);
  VoxelSet gpu = gpuVoxels(triangles, resolution, "off");
  size_t missing = 0;
  for (const auto& v : reference) missing += !gpu.count(v);
  EXPECT_GT(missing, reference.size() / 4);
}

// ---- atomic moving average ----

glm::dvec3 testColor(uint32_t i) {
  glm::dvec3 c = glm::dvec3(0.754877666f, 0.569840296f, 0.3183098862f) * static_cast<double>(static_cast<float>(i + 1));
  return c - glm::floor(c);
}

TEST_F(VoxelTest, AtomicAverageOfNFragmentsStaysNearTheirMean) {
  gl::Program program({"voxel average test", {"tests/voxel_average.comp"}, {}});
  gl::Texture target("average target", {GL_TEXTURE_3D, GL_R32UI, 1, 1, 1, 1});
  gl::Texture second("second average target", {GL_TEXTURE_3D, GL_R32UI, 1, 1, 1, 1});
  gpu::VoxelStats zero{};
  gl::Buffer stats("stats", sizeof(zero), &zero);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_STATS, stats.get());
  gpu::VoxelUniforms uniforms{};
  uniforms.volume = glm::vec4(1.0f);  // a volume of one voxel, stored densely: voxel (0, 0, 0) is texel (0, 0, 0)
  gl::Buffer voxelBlock("voxel uniforms", sizeof(uniforms), &uniforms);
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_VOXEL, voxelBlock.get());
  // Bound, in 8-bit steps, on |stored - mean| per channel. Each update rounds to the nearest step (error <= 0.5), and
  // the running mean weights earlier rounding errors by k/n, so the error stays a few steps for N <= 255. Past 255
  // the count saturates and the value becomes an exponential moving average over ~the last 255 writes, whose
  // distance from the mean of all N depends on the order writers land; for these colours it stays within 8 steps.
  // Merged groups (group > 1: each writer folds the exact mean of `group` colours in with weight `group`, as the
  // compute voxelizer's group averages do) round once per merge, so the same bounds hold. pair: the same colours
  // into `target` and, as .zxy, into `second` at once through the interleaved two-image loop (MERGE2).
  const std::vector<std::pair<uint32_t, double>> cases = {{1, 0.5}, {7, 2.0}, {255, 6.0}, {1000, 8.0}};
  for (uint32_t pair : {0u, 1u})
    for (uint32_t group : {1u, 16u})
      for (auto [count, bound] : cases) {
        SCOPED_TRACE("group " + std::to_string(group) + " pair " + std::to_string(pair));
        glm::dvec3 mean(0.0);
        for (uint32_t i = 0; i < count; ++i) mean += testColor(i);
        mean /= count;
        for (int run = 0; run < 5; ++run) {
          const GLuint empty = 0;
          glClearTexImage(target.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
          glClearTexImage(second.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &empty);
          glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, target.get(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
          glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, second.get(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
          glProgramUniform1ui(program.get(), LUCENT_LOC_TEST_COUNT, count);
          glProgramUniform1ui(program.get(), LUCENT_LOC_TEST_GROUP, group);
          glProgramUniform1ui(program.get(), LUCENT_LOC_TEST_PAIR, pair);
          program.use();
          glDispatchCompute((count + 63) / 64, 1, 1);
          glMemoryBarrier(GL_ALL_BARRIER_BITS);
          for (int image = 0; image < (pair ? 2 : 1); ++image) {
            uint32_t stored = readVolume(image == 0 ? target : second)[0];
            glm::dvec3 value(stored & 255u, (stored >> 8) & 255u, (stored >> 16) & 255u);
            glm::dvec3 expected = image == 0 ? mean : glm::dvec3(mean.z, mean.x, mean.y);
            EXPECT_EQ(stored >> 24, std::min(count, 255u)) << "count " << count << " image " << image;
            for (int c = 0; c < 3; ++c)
              EXPECT_LE(std::abs(value[c] - expected[c] * 255.0), bound)
                  << "N " << count << " run " << run << " channel " << c << " image " << image;
          }
        }
      }
  gpu::VoxelStats result{};
  glGetNamedBufferSubData(stats.get(), 0, sizeof(result), &result);
  EXPECT_EQ(result.counters.x, 0u) << "writers dropped after exhausting their retries";
}

// ---- anisotropic mipmaps against a CPU integration ----

using Texels = std::vector<glm::vec4>;

Texels cpuIntegrate(const Texels& children, int childSize, int direction) {
  int size = childSize / 2, axis = direction / 2;
  bool negative = direction % 2 == 1;
  Texels out(static_cast<size_t>(size) * size * size);
  auto at = [&](int x, int y, int z) { return children[(static_cast<size_t>(z) * childSize + y) * childSize + x]; };
  for (int z = 0; z < size; ++z)
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x) {
        glm::vec4 sum(0.0f);
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) {
            glm::ivec3 near(0), far(0);
            int other[2] = {i, j}, k = 0;
            for (int c = 0; c < 3; ++c)
              if (c != axis) near[c] = far[c] = other[k++];
            near[axis] = negative ? 1 : 0;
            far[axis] = negative ? 0 : 1;
            glm::ivec3 base(2 * x, 2 * y, 2 * z);
            glm::vec4 front = at(base.x + near.x, base.y + near.y, base.z + near.z);
            glm::vec4 back = at(base.x + far.x, base.y + far.y, base.z + far.z);
            sum += front + (1.0f - front.w) * back;
          }
        out[(static_cast<size_t>(z) * size + y) * size + x] = sum * 0.25f;
      }
  return out;
}

// How much of a voxel with stored normal bits `normal` (RGBA8: xyz * 0.5 + 0.5, write count in alpha) the first
// directional level shows to a cone travelling along axis direction `direction` (+X, -X, +Y, -Y, +Z, -Z): all of it
// from the side the normal faces and edge-on, none from 30 degrees behind, linear between; all of it where the voxel
// is empty or its normal is shorter than 0.25 (opposite faces in one voxel).
float cpuFacing(uint32_t normal, int direction) {
  if ((normal >> 24) == 0u) return 1.0f;
  glm::vec3 n(static_cast<float>(normal & 255u), static_cast<float>((normal >> 8) & 255u),
              static_cast<float>((normal >> 16) & 255u));
  n = n / 255.0f * 2.0f - 1.0f;
  float length = glm::length(n);
  if (length < 0.25f) return 1.0f;
  float towardsCone = -(n[direction / 2] / length) * (direction % 2 == 1 ? -1.0f : 1.0f);
  return std::clamp(1.0f + 2.0f * towardsCone, 0.0f, 1.0f);
}

TEST_F(VoxelTest, AnisotropicMipsMatchCpuIntegration) {
  test::SceneBuilder b;
  Scene scene = b.build();
  Settings settings;
  applySetting(settings, "voxel.resolution=32");
  VoxelVolume volume = createVoxelVolume(scene, settings);
  // Random premultiplied radiance: opacity 0, 1 or in between, colour <= opacity * 4 (HDR).
  std::mt19937 random(7);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  Texels base(32 * 32 * 32);
  for (glm::vec4& t : base) {
    float r = unit(random);
    float a = r < 0.4f ? 0.0f : r < 0.7f ? 1.0f : unit(random);
    t = glm::vec4(unit(random) * 4.0f * a, unit(random) * 4.0f * a, unit(random) * 4.0f * a, a);
  }
  // Random stored normals: any direction, a fifth of them short (two-sided), a tenth of the voxels empty.
  std::vector<uint32_t> normals(base.size());
  for (uint32_t& n : normals) {
    glm::vec3 v(unit(random) * 2.0f - 1.0f, unit(random) * 2.0f - 1.0f, unit(random) * 2.0f - 1.0f);
    if (unit(random) < 0.2f) v *= 0.1f;
    auto channel = [](float c) { return static_cast<uint32_t>(std::lround((c * 0.5f + 0.5f) * 255.0f)); };
    uint32_t count = unit(random) < 0.1f ? 0u : 1u;
    n = channel(v.x) | channel(v.y) << 8 | channel(v.z) << 16 | count << 24;
  }
  // A graph of two passes: one that creates the radiance volume and uploads `base`, then the mip pass.
  struct UploadRadiance final : Pass {
    Texels* texels = nullptr;
    std::vector<uint32_t>* normals = nullptr;
    const char* name() const override { return "upload radiance"; }
    bool enabled(const Frame&) const override { return true; }
    void declare(PassBuilder& b, const Frame&) const override {
      b.create(Res::voxelRadiance, texture3D("test radiance", GL_RGBA16F, 32));
      b.create(Res::voxelNormal, texture3D("test normals", GL_R32UI, 32));
    }
    void execute(Frame& frame) override {
      // Round to half floats first, as the GPU stores them, so the CPU integrates the same inputs.
      GLuint radiance = frame.resources.texture(Res::voxelRadiance).get();
      glTextureSubImage3D(radiance, 0, 0, 0, 0, 32, 32, 32, GL_RGBA, GL_FLOAT, texels->data());
      glGetTextureImage(radiance, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(texels->size() * 16), texels->data());
      glTextureSubImage3D(frame.resources.texture(Res::voxelNormal).get(), 0, 0, 0, 0, 32, 32, 32, GL_RED_INTEGER,
                          GL_UNSIGNED_INT, normals->data());
    }
    std::vector<gl::ProgramDesc> programs() const override { return {}; }
  };
  auto upload = std::make_unique<UploadRadiance>();
  upload->texels = &base;
  upload->normals = &normals;
  FrameGraph graph;
  graph.add(std::move(upload));
  graph.add(std::make_unique<VoxelMipPass>());
  GpuScene gpuScene(scene);
  gl::GpuTimers timers;
  gpu::FrameUniforms uniforms{};
  ShadowViews shadows;
  Frame frame{settings, gpuScene, timers, graph.resources(), uniforms, 8, 8, shadows, &volume};
  graph.run(frame, {});
  ASSERT_EQ(graph.ranLastFrame(), (std::vector<std::string>{"upload radiance", "voxel mipmaps"}));

  for (int d = 0; d < 6; ++d) {
    // The first level sees each voxel as it faces the direction; the levels above integrate the level below.
    Texels level = base;
    for (size_t i = 0; i < level.size(); ++i) level[i] *= cpuFacing(normals[i], d);
    int size = 32;
    for (int l = 0; l < volume.directionalLevels; ++l) {
      level = cpuIntegrate(level, size, d);
      size /= 2;
      Texels gpu(level.size());
      glGetTextureImage(graph.resources().texture(Res::voxelDirectional, d).get(), l, GL_RGBA, GL_FLOAT,
                        static_cast<GLsizei>(gpu.size() * 16), gpu.data());
      double worst = 0;
      for (size_t i = 0; i < gpu.size(); ++i)
        for (int c = 0; c < 4; ++c)
          worst = std::max(worst, static_cast<double>(std::abs(gpu[i][c] - level[i][c]) / std::max(1.0f, level[i][c])));
      // Each level is stored as half floats, and the float-to-half conversion of an image store may truncate
      // (llvmpipe does): relative error up to 2^-10 per stored value. The CPU continues from the GPU's stored level,
      // so errors do not compound across levels.
      EXPECT_LE(worst, 1.0 / 1024.0 + 1e-6) << "direction " << d << " level " << l;
      for (size_t i = 0; i < gpu.size(); ++i) level[i] = gpu[i];  // continue from the GPU's rounded values
    }
  }
}

// ---- cone tracing with analytic answers ----

struct Readback {
  ImageRGBA32F image;
  double mean(int channel, int x0 = 0, int y0 = 0, int x1 = -1, int y1 = -1) const {
    if (x1 < 0) x1 = image.width, y1 = image.height;
    double sum = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) sum += image.pixels[(static_cast<size_t>(y) * image.width + x) * 4 + channel];
    return sum / ((x1 - x0) * (y1 - y0));
  }
  float min(int channel) const {
    float m = 1e30f;
    for (size_t i = 0; i < image.pixels.size(); i += 4) m = std::min(m, image.pixels[i + channel]);
    return m;
  }
  float max(int channel) const {
    float m = -1e30f;
    for (size_t i = 0; i < image.pixels.size(); i += 4) m = std::max(m, image.pixels[i + channel]);
    return m;
  }
};

// One frame once the bounce light has converged (voxel.feedback, the default), as `lucent render` draws it.
Readback renderView(const Scene& scene, const std::vector<std::string>& assignments, int camera = 0) {
  Settings settings;
  applySetting(settings, "voxel.resolution=64");
  for (const std::string& a : assignments) applySetting(settings, a);
  Renderer renderer(scene, settings);
  renderer.settle(sceneCamera(scene, camera, 1.0f), 48, 48);
  return {renderer.readHdr()};
}

Camera perspective(float yfov) {
  Camera c;
  c.yfov = yfov;
  c.znear = 0.01f;
  return c;
}

// A closed 2 m box of grey walls, seen from inside.
Scene closedGreyBox() {
  test::SceneBuilder b;
  Material grey;
  grey.metallic = 0.0f;
  grey.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
  b.addBox(glm::vec3(-1), glm::vec3(1), true, b.addMaterial(grey));
  b.addCamera(perspective(1.2f), {0, 0, 0.5f}, {0, -0.3f, -1});
  return b.build();
}

// A closed 2 m box whose black walls emit radiance L, seen from inside.
Scene emissiveFurnace(float L) {
  test::SceneBuilder b;
  Material emitter;
  emitter.metallic = 0.0f;
  emitter.baseColorFactor = glm::vec4(0, 0, 0, 1);
  emitter.emissiveFactor = glm::vec3(1.0f);
  emitter.emissiveStrength = L;
  b.addBox(glm::vec3(-1), glm::vec3(1), true, b.addMaterial(emitter));
  b.addCamera(perspective(1.2f), {0.2f, -0.1f, 0.3f}, {-0.5f, -1, -1});
  return b.build();
}

TEST_F(VoxelTest, PointInsideClosedBoxIsFullyOccluded) {
  Readback ao = renderView(closedGreyBox(), {"render.debugView=ambient-occlusion"});
  // Every cone ends on a wall: AO is the occlusion threshold (0.99) wherever the cones' footprints stay on one wall.
  // Near the box's edges and corners a coarse footprint straddles two walls and the trilinear blend with the
  // (transparent) room interior lets a cone stop short; measured worst pixel 0.894.
  EXPECT_GT(ao.mean(0), 0.97);
  EXPECT_GT(ao.min(0), 0.85f);
}

TEST_F(VoxelTest, PlaneUnderOpenSkyHasLittleOcclusion) {
  // Physically AO is 0 here. The first directional level hides a voxel from behind, so the plane's own voxels occlude
  // the cones that leave it from above much less than they did. With the default surface lift
  // (cone.surfaceLift = 1: samples raised until their footprint clears the tangent plane by 1.5 diameters) it is
  // 0.054 at most (64^3, 6 cones, the plane in a volume twice its size; 0.15 when the voxels were seen from behind
  // too), 0.32 without the lift (0.72 then). With cone.surfaceLift = 2 (three diameters) 0.0065 at most; that lift
  // costs accuracy in the enclosed scenes (docs/ACCURACY.md), so it is a setting, not the default.
  test::SceneBuilder b;
  Material grey;
  grey.metallic = 0.0f;
  b.addQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, b.addMaterial(grey));
  b.addCamera(perspective(0.6f), {0, 0, 2}, {0, 0, 0});
  Scene scene = b.build();
  auto ao = [&](const char* lift) {
    return renderView(scene,
                      {"render.debugView=ambient-occlusion", "voxel.volumeSize=4", "voxel.volumeCenter=[0,0,0]", lift});
  };
  Readback lifted = ao("cone.surfaceLift=1"), noLift = ao("cone.surfaceLift=0"), high = ao("cone.surfaceLift=2");
  EXPECT_LT(lifted.max(0), 0.08f);
  EXPECT_LT(lifted.max(0), 0.5f * noLift.mean(0));  // the lift removes most of the self-occlusion
  EXPECT_LT(high.max(0), 0.01f);                    // near 0
}

TEST_F(VoxelTest, EmissiveFurnaceGivesIrradianceOfTheWalls) {
  // Every wall emits L and reflects nothing: the irradiance anywhere inside is pi L, so the indirect-diffuse view
  // (irradiance / pi) must read L: this catches cone weights that do not integrate the cosine lobe to pi and
  // normalization errors (a wrong weight moves the mean by its whole share, 1/N or more). Mean within 5%: the cones
  // stop at the occlusion threshold (0.99) and lose that remaining fraction, and the narrow cones of the 16-cone set
  // more often end on the blended last sample at the volume's boundary (measured 3.9% low; 4, 6 and 9 cones < 3%).
  // Worst pixel within 12%: at the box's edges coarse footprints straddle two walls (as in
  // PointInsideClosedBoxIsFullyOccluded; measured 0.895 L).
  const float L = 2.0f;
  Scene scene = emissiveFurnace(L);
  // Downsampled tracing (one trace per 2x2 or 4x4 block, upsampled by depth and normal) must keep the answer: its
  // weights are normalized, so pixels between traces of the same value get that value.
  for (const char* cones : {"4", "6", "9", "16", "6 downsample=2", "6 downsample=4"}) {
    SCOPED_TRACE(cones);
    std::string set(cones);
    std::string downsample = set.size() > 2 ? set.substr(set.find('=') + 1) : "1";
    Readback irradiance =
        renderView(scene, {"render.debugView=indirect-diffuse", "cone.diffuseCones=" + set.substr(0, set.find(' ')),
                           "cone.downsample=" + downsample});
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(irradiance.mean(c), L, 0.05 * L) << c;
      EXPECT_GT(irradiance.min(c), 0.88f * L) << c;
      EXPECT_LT(irradiance.max(c), 1.02f * L) << c;
    }
  }
}

TEST_F(VoxelTest, DownsampledConeTracingStaysCloseToFullResolution) {
  // The default scene's indirect diffuse light traced per pixel and per 2x2 / 4x4 block (96x96 pixels, 64^3). The
  // image's mean moves only a little: the upsampling's weights are normalized, and the traced pixel of a block is its
  // nearest surface, a pixel or two from the others (measured +1.4 % / +3.0 %). Per pixel, the full-resolution trace
  // changes from pixel to pixel with the voxels its cones cross, which the upsampling smooths: the median pixel
  // differs by 2.3 % / 7.8 % of the image's mean (90th percentile 14 % / 37 %, at contact shadows and edges). These
  // bounds guard the upsampling against gross errors (a wrong block, unnormalized weights); its error against the
  // path-traced reference is what docs/ACCURACY.md measures.
  Scene scene = loadDefaultScene();
  auto indirect = [&](int downsample) {
    Settings settings;
    applySetting(settings, "voxel.resolution=64");
    applySetting(settings, "render.debugView=indirect-diffuse");
    applySetting(settings, "cone.downsample=" + std::to_string(downsample));
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), 96, 96);
    return renderer.readHdr();
  };
  ImageRGBA32F full = indirect(1);
  double fullMean = 0;
  for (size_t i = 0; i < full.pixels.size(); i += 4) fullMean += full.pixels[i + 1];
  fullMean /= static_cast<double>(full.pixels.size() / 4);
  ASSERT_GT(fullMean, 0.01);
  for (int downsample : {2, 4}) {
    SCOPED_TRACE(downsample);
    ImageRGBA32F low = indirect(downsample);
    double mean = 0;
    std::vector<double> differences;
    for (size_t i = 0; i < low.pixels.size(); i += 4) {
      mean += low.pixels[i + 1];
      differences.push_back(std::abs(low.pixels[i + 1] - full.pixels[i + 1]) / fullMean);
    }
    mean /= static_cast<double>(low.pixels.size() / 4);
    std::nth_element(differences.begin(), differences.begin() + differences.size() / 2, differences.end());
    EXPECT_NEAR(mean, fullMean, (downsample == 2 ? 0.03 : 0.06) * fullMean);
    EXPECT_LT(differences[differences.size() / 2], downsample == 2 ? 0.05 : 0.15);
  }
}

// A closed box whose walls of albedo a emit L: the furnace. Its radiance is L (1 + a + a^2 + ...) = L / (1 - a).
Scene albedoFurnace(float L, float a) {
  test::SceneBuilder b;
  Material wall;
  wall.metallic = 0.0f;
  wall.baseColorFactor = glm::vec4(a, a, a, 1);
  wall.emissiveFactor = glm::vec3(1.0f);
  wall.emissiveStrength = L;
  b.addBox(glm::vec3(-1), glm::vec3(1), true, b.addMaterial(wall));
  b.addCamera(perspective(1.2f), {0.2f, -0.1f, 0.3f}, {-0.5f, -1, -1});
  return b.build();
}

TEST_F(VoxelTest, FixedBouncesGiveEmittedLightNBounces) {
  // Without feedback, voxel.bounces = N bounces after every source: the walls' emitted light L, then N bounces, each
  // the reflection (a times it) of the irradiance the one before left: the indirect-diffuse view reads (1 + a) L,
  // (1 + a + a^2) L, (1 + a + a^2 + a^3) L. The first bounce of emitted light is the gather through the mips of the
  // emission alone (shadow-mapped light gets its first from injection). Same tolerance as the emissive furnace
  // above (5 % on the mean; each gather loses 2-4 % at the walls on the volume's boundary).
  // voxel.bounces = 0 gathers nothing: L.
  const float L = 1.0f, a = 0.5f;
  Scene scene = albedoFurnace(L, a);
  float expected = 0.0f, term = L;
  for (int bounces = 0; bounces <= 3; ++bounces, term *= a) {
    SCOPED_TRACE(bounces);
    expected += term;
    Readback view = renderView(scene, {"render.debugView=indirect-diffuse", "voxel.feedback=false",
                                       "voxel.bounces=" + std::to_string(bounces)});
    EXPECT_NEAR(view.mean(1), expected, 0.05 * expected);
  }
}

TEST_F(VoxelTest, FeedbackConvergesToEveryBounceOfTheFurnace) {
  // With feedback (the default) the emitted light bounces until it converges: L / (1 - a), 2 L for a = 1/2. Every
  // gather loses what the one-bounce furnace above loses (its walls lie on the volume's boundary, where cones that
  // leave with some transmittance left see the black sky: 2-4 % low), and the loss compounds over the bounces:
  // L / (1 - a (1 - e)) with e = 0.037 is the measured 1.928 L (-3.6 %). Mean within 5 %, every stagger converging
  // to the same answer, no pixel far from it.
  const float L = 1.0f, a = 0.5f;
  Scene scene = albedoFurnace(L, a);
  for (const char* stagger : {"1", "2", "8"}) {
    SCOPED_TRACE(stagger);
    Readback view =
        renderView(scene, {"render.debugView=indirect-diffuse", std::string("voxel.feedbackStagger=") + stagger});
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(view.mean(c), L / (1 - a), 0.05 * L / (1 - a)) << c;
      EXPECT_GT(view.min(c), 0.85f * L / (1 - a)) << c;
    }
  }
}

TEST_F(VoxelTest, FeedbackReachesOnePercentInAFewSweepsAndThenStops) {
  // The furnace of albedo 1/2 converges geometrically: frame t (stagger 1) holds 1 + a + ... + a^t of the answer,
  // within 1 % after log(0.01) / log(a) = 6.6 sweeps. Measured frame by frame on the indirect-diffuse view: 1 % is
  // reached within stagger x 8 frames (a sweep is `stagger` frames; one more for the frame the mips lag behind the
  // gathers). Once settled the bounce pass stops: later frames are the same image bit for bit (no flicker), and
  // nothing of the volume runs.
  const float L = 1.0f, a = 0.5f;
  Scene scene = albedoFurnace(L, a);
  for (int stagger : {1, 2, 4}) {
    SCOPED_TRACE(stagger);
    Settings settings;
    for (std::string set : {"voxel.resolution=64", "render.debugView=indirect-diffuse", "cone.downsample=1"})
      applySetting(settings, set);
    settings.voxel.feedbackStagger = stagger;
    Renderer renderer(scene, settings);
    CameraView view = sceneCamera(scene, 0, 1.0f);
    std::vector<double> means;
    for (int frame = 0; frame < 200 && !(frame > 0 && renderer.settled()); ++frame) {
      renderer.render(view, 32, 32);
      means.push_back(Readback{renderer.readHdr()}.mean(1));
    }
    ASSERT_TRUE(renderer.settled()) << "not settled after " << means.size() << " frames";
    double final = means.back();
    size_t within = 0;
    while (within < means.size() && std::abs(means[within] - final) > 0.01 * final) ++within;
    EXPECT_LE(within + 1, static_cast<size_t>(8 * stagger)) << "frames to 1 % of the converged light";
    std::printf("stagger %d: within 1 %% after %zu frames, settled after %zu\n", stagger, within + 1, means.size());
    ImageRGBA32F settled = renderer.readHdr();
    for (int frame = 0; frame < 3; ++frame) {
      renderer.render(view, 32, 32);
      const auto& passes = renderer.timers().passesThisFrame();
      EXPECT_EQ(std::count(passes.begin(), passes.end(), "voxel bounce"), 0);
      EXPECT_EQ(renderer.readHdr().pixels, settled.pixels);
    }
  }
}

TEST_F(VoxelTest, FeedbackSettlesAgainAfterALightMoves) {
  // The built-in Cornell box: settle, move its light, settle again from the bounce light it had: the image equals a
  // fresh renderer's with the light already there (mean within 0.5 %, the change tolerance's reach). A small move
  // starts close to the answer and settles in fewer frames than a fresh renderer takes (which starts from nothing);
  // a large one in no more.
  Scene moved = loadDefaultScene();
  ASSERT_FALSE(moved.lightNodes.empty());
  Node& light = moved.nodes[static_cast<size_t>(moved.lightNodes[0])];
  glm::mat4 original = light.world;
  Settings settings;
  applySetting(settings, "voxel.resolution=32");
  CameraView view = sceneCamera(moved, 0, 1.0f);
  Renderer renderer(moved, settings);
  int first = renderer.settle(view, 32, 32);
  for (float step : {0.02f, 0.25f}) {
    SCOPED_TRACE(step);
    light.world = glm::translate(glm::mat4(1.0f), glm::vec3(step, -0.4f * step, 0.8f * step)) * original;
    renderer.invalidateLighting();
    int again = renderer.settle(view, 32, 32);
    Readback after{renderer.readHdr()};
    Renderer fresh(moved, settings);
    int fromScratch = fresh.settle(view, 32, 32);
    Readback expected{fresh.readHdr()};
    EXPECT_TRUE(renderer.settled());
    EXPECT_NEAR(after.mean(1), expected.mean(1), 0.005 * expected.mean(1));
    if (step < 0.1f)
      EXPECT_LT(again, fromScratch);
    else
      EXPECT_LE(again, fromScratch);
    std::printf("settled after %d frames; after a %.2f m move %d, from scratch %d\n", first, step, again, fromScratch);
    light.world = original;
    renderer.invalidateLighting();
    renderer.settle(view, 32, 32);
  }
}

// The sealed two-room scene: a hall split at x = offset by a wall two voxels thick (64^3 volume over 2 m: 3.1 cm
// voxels, the wall 6.25 cm); the hall's own walls are as thick, so the rooms are sealed at the voxel scale (a
// one-voxel shell holds both of its faces in the same voxels). Room A (x < offset) has a floor panel of radiance 10;
// room B sees only grey surfaces lit by nothing: physically it is black. Returns the dark room's and the lit room's
// indirect-diffuse views.
std::pair<Readback, Readback> twoRooms(float offset, const std::vector<std::string>& extra) {
  const float voxel = 2.0f / 64.0f, wall = 2.0f * voxel;
  test::SceneBuilder b;
  Material grey, glow;
  grey.metallic = glow.metallic = 0.0f;
  grey.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
  glow.baseColorFactor = glm::vec4(0, 0, 0, 1);
  glow.emissiveFactor = glm::vec3(1.0f);
  glow.emissiveStrength = 10.0f;
  int g = b.addMaterial(grey), e = b.addMaterial(glow);
  glm::vec3 lo(-0.9f, 0.0f, -0.45f), hi(0.9f, 0.9f, 0.45f);
  b.addBox(lo, hi, true, g);                                                                // the hall's inner faces
  b.addBox(lo - wall, hi + wall, false, g);                                                 // and its outer faces
  b.addBox({offset - 0.5f * wall, 0, lo.z}, {offset + 0.5f * wall, hi.y, hi.z}, false, g);  // the dividing wall
  b.addQuad({-0.5f, 0.01f, 0}, {0.35f, 0, 0}, {0, 0, -0.35f}, e);            // glowing floor panel in room A, facing up
  b.addCamera(perspective(1.0f), {0.8f, 0.7f, 0.0f}, {0.2f, 0.2f, 0.0f});    // in room B, facing its floor and wall
  b.addCamera(perspective(1.0f), {-0.8f, 0.7f, 0.0f}, {-0.2f, 0.2f, 0.0f});  // the same view of room A
  Scene scene = b.build();
  std::vector<std::string> settings = {"render.debugView=indirect-diffuse", "voxel.volumeSize=2.0",
                                       "voxel.volumeCenter=[0, 0.45, 0]"};
  settings.insert(settings.end(), extra.begin(), extra.end());
  return {renderView(scene, settings, 0), renderView(scene, settings, 1)};
}

TEST_F(VoxelTest, SealedTwoRoomsLeakNoLightThroughATwoVoxelWallWithThinWalls) {
  // With voxel.thinWalls (glsl/lib/voxel_walls.glsl) no light reaches room B, at 32 positions of the wall a quarter
  // voxel apart (8 voxels: every phase of the wall against directional levels 0 to 2, and four of level 3). Without
  // it the same scene leaks irradiance / pi up to 0.085 into room B (mean 0.0048; the lit room's mean is 0.47-0.51):
  // coarse footprints beside and across the wall read the lit room's side of it (docs/ACCURACY.md, "Thin walls").
  // The positions are a test of the cones, with the light of the panel alone (voxel.bounces=0 without feedback: the
  // panel's light reaches room A's walls through the cones, but no voxel holds it). Once the panel's light bounces
  // (one fixed bounce, or the feedback), room A's walls hold it, the dividing wall's lit face too, and thin walls do
  // not keep that face's light from room B: 0.06 there with one bounce, up to 0.3 converged, at offsets of 1.5 and
  // 3.25 voxels (docs/ACCURACY.md, "Known limits": open).
  const float voxel = 2.0f / 64.0f;
  for (int step = 0; step < 32; ++step) {
    float offset = 0.25f * voxel * static_cast<float>(step);
    SCOPED_TRACE(offset / voxel);
    auto [dark, lit] = twoRooms(offset, {"voxel.thinWalls=true", "voxel.feedback=false", "voxel.bounces=0"});
    EXPECT_GT(lit.mean(0), 0.3);  // the lit room is lit: the measurement below means something
    EXPECT_EQ(dark.max(0), 0.0f);
  }
  // Tracing every pixel (cone.downsample = 1) instead of one per 2x2 block gives cones from more surface points,
  // some within a voxel of the wall's face. Two ways through that only they found, each fixed and measured here
  // (glsl/lib/cone_trace.glsl): the base level's trilinear read reaching the far face's voxel from the wall's hollow
  // core (keepBaseToWallSide), and a cone passing level 1's plane of the wall while it tested only level 0, and
  // level 0's while it tested only levels 1 and 2 (crossingStart): up to 4.4e-4 at 6 and 6.25 voxels before.
  for (int step = 0; step < 32; ++step) {
    float offset = 0.25f * voxel * static_cast<float>(step);
    SCOPED_TRACE(offset / voxel);
    auto [dark, lit] =
        twoRooms(offset, {"voxel.thinWalls=true", "cone.downsample=1", "voxel.feedback=false", "voxel.bounces=0"});
    EXPECT_EQ(dark.max(0), 0.0f);
  }
}

TEST_F(VoxelTest, TwoRoomAssetIsBlackWithThinWallsAndSceneBounds) {
  // assets/two_room_leak_2vox.gltf: the camera in room B sees only room B, which no light reaches (its path-traced
  // reference is black). Its 0.4 m (4-voxel) shell is hollow: cones leave room B through it into the cubic
  // volume's empty margin, whose coarse texels hold room A's light blurred (the volume is 6.4 m, the scene
  // 6.4 x 3.2 x 3.2). Without cone.sceneBounds (samples beyond the scene's bounds keep their opacity, bring no light)
  // the image's mean is 0.0107 even with thin walls (0.0244 with neither, 0.0132 with scene bounds only; 160x90).
  Scene scene = loadGltf(std::filesystem::path(LUCENT_SOURCE_DIR) / "assets/two_room_leak_2vox.gltf");
  // The default (bounce feedback) converged; the other cases one frame without it, as they test the cones.
  auto render = [&](const std::vector<std::string>& extra) {
    Settings settings;
    for (const char* a : {"voxel.resolution=64", "voxel.thinWalls=true", "cone.sceneBounds=true"})
      applySetting(settings, a);
    if (!extra.empty()) applySetting(settings, "voxel.feedback=false");
    for (const std::string& a : extra) applySetting(settings, a);
    Renderer renderer(scene, settings);
    renderer.settle(sceneCamera(scene, 0, 128.0f / 72.0f), 128, 72);
    return Readback{renderer.readHdr()};
  };
  Readback image = render({});
  EXPECT_EQ(image.max(0), 0.0f);
  // Every pixel traced (cone.downsample = 1): before crossingStart one pixel where the dividing wall meets the
  // floor and a side wall saw 0.0126 (160x90), from a cone that passed the wall's planes between the levels it tested.
  Readback perPixel = render({"cone.downsample=1"});
  EXPECT_EQ(perPixel.max(0), 0.0f);
  // Every cone tracer has the thin-walls variant: the per-voxel second bounce (else room A's bounce light reaches
  // room B's voxels: mean 0.0085 at 160x90) and forward shading (mean 0.013 without it).
  EXPECT_EQ(render({"voxel.bounces=2"}).max(0), 0.0f);
  EXPECT_EQ(render({"render.shading=forward"}).max(0), 0.0f);
  Readback withoutBounds = render({"cone.sceneBounds=false"});
  // The leak this guards against is there without it: mean 0.0047 here (128x72, the cones' light weighted by the
  // BRDF's directional albedo; 0.0107 at 160x90 when Schlick's F at N.V weighted it), exactly 0 with it.
  EXPECT_GT(withoutBounds.mean(0), 0.002);
}

TEST_F(VoxelTest, ThinWallsKeepTheClosedBoxAndTheEmissiveFurnace) {
  // voxel.thinWalls changes where coarse samples read and ends cones at walls they cross: a closed box stays closed
  // (AO as PointInsideClosedBoxIsFullyOccluded) and a box of walls emitting L still gives irradiance L on average
  // (as EmissiveFurnaceGivesIrradianceOfTheWalls, 5 %). Its worst pixel is 0.876 L (0.895 L without: samples beside
  // the thick walls no longer read past them).
  Readback ao = renderView(closedGreyBox(), {"render.debugView=ambient-occlusion", "voxel.thinWalls=true"});
  EXPECT_GT(ao.mean(0), 0.97);
  EXPECT_GT(ao.min(0), 0.85f);

  const float L = 2.0f;
  Readback irradiance = renderView(emissiveFurnace(L),
                                   {"render.debugView=indirect-diffuse", "cone.downsample=1", "voxel.thinWalls=true"});
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(irradiance.mean(c), L, 0.05 * L) << c;
    EXPECT_LT(irradiance.max(c), 1.02f * L) << c;
  }
}

TEST_F(VoxelTest, MovingADynamicNodeMatchesAFullVoxelizationOfTheMovedScene) {
  // A floor, a static block and a dynamic block. Moving the dynamic block re-voxelizes only the box of voxels it left
  // and entered; the volume must then equal a from-scratch voxelization of the scene with the block already moved.
  auto build = [](glm::vec3 offset, std::vector<int>* dynamicNodes) {
    test::SceneBuilder b;
    Material grey, red;
    grey.metallic = red.metallic = 0.0f;
    red.baseColorFactor = glm::vec4(0.9f, 0.1f, 0.1f, 1.0f);
    int g = b.addMaterial(grey), r = b.addMaterial(red);
    b.addQuad({0, 0, 0}, {1, 0, 0}, {0, 0, -1}, g);              // floor, facing up
    b.addBox({-0.6f, 0, -0.2f}, {-0.3f, 0.4f, 0.1f}, false, g);  // static block
    size_t first = b.scene.nodes.size();
    b.addBox(glm::vec3(0.1f, 0, -0.1f) + offset, glm::vec3(0.35f, 0.3f, 0.15f) + offset, false, r);  // dynamic
    for (size_t i = first; i < b.scene.nodes.size(); ++i) {
      b.scene.nodes[i].dynamic = true;
      if (dynamicNodes) dynamicNodes->push_back(static_cast<int>(i));
    }
    return b.build();
  };
  for (const char* voxelizer : {"rasterizer", "compute"}) {
    SCOPED_TRACE(voxelizer);
    Settings settings;
    for (const char* a : {"voxel.resolution=32", "voxel.volumeSize=2.2", "voxel.volumeCenter=[0, 0.5, 0]"})
      applySetting(settings, a);
    applySetting(settings, std::string("voxel.voxelizer=") + voxelizer);
    const glm::vec3 offset(0.2f, 0.1f, -0.3f);
    std::vector<int> dynamicNodes;
    Scene scene = build(glm::vec3(0.0f), &dynamicNodes);
    Renderer moving(scene, settings);
    CameraView view = sceneCamera(scene, -1, 1.0f);
    moving.render(view, 8, 8);
    size_t drawsAfterFirst = moving.voxels()->counters.drawsVoxelized;
    for (int node : dynamicNodes) moving.setNodeWorld(node, glm::translate(glm::mat4(1.0f), offset));
    moving.render(view, 8, 8);
    const VoxelCounters& c = moving.voxels()->counters;
    EXPECT_EQ(c.voxelizations, 1u);
    EXPECT_EQ(c.partialVoxelizations, 1u);
    EXPECT_LT(c.drawsVoxelized - drawsAfterFirst, drawsAfterFirst) << "the partial pass skips draws far from the block";

    Scene moved = build(offset, nullptr);
    Renderer fresh(moved, settings);
    fresh.render(view, 8, 8);
    std::vector<uint32_t> a = readVolume(moving.resources().texture(Res::voxelAlbedo)),
                          b = readVolume(fresh.resources().texture(Res::voxelAlbedo));
    ASSERT_EQ(a.size(), b.size());
    size_t occupied = 0, differ = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      bool oa = a[i] >> 24, ob = b[i] >> 24;
      occupied += oa;
      differ += oa != ob;
      if (oa && ob) {  // same fragments in another order: averages may differ by a rounding step or two per channel
        for (int channel = 0; channel < 3; ++channel) {
          EXPECT_LE(std::abs(int((a[i] >> (8 * channel)) & 255u) - int((b[i] >> (8 * channel)) & 255u)), 2) << i;
        }
      }
    }
    EXPECT_GT(occupied, 100u);
    EXPECT_EQ(differ, 0u) << "voxels occupied in one volume and not the other";
  }
}

TEST_F(VoxelTest, ComputeVoxelizerMatchesTheRasterizer) {
  // The default scene (flat-coloured box walls and blocks, an emissive ceiling panel) at 64^3: the compute voxelizer
  // marks exactly the voxels the rasterizer does with exact coverage (the same candidates and test). Where both took
  // the same number of triangles, it writes the same albedo, normal and emission, up to the rounding of averages
  // taken in another order (its attributes come from another point of the triangle, which on flat faces of one
  // colour changes nothing). The counts differ only where a triangle merely touches a voxel's face: the overlap test
  // (a hair wider than the voxel) takes it, and the compute voxelizer offers that voxel as a candidate, while
  // the rasterizer takes only the layer its plane's depth falls in (a plane exactly on a layer boundary touches two).
  // The fitted volume's one-voxel margin puts the box's outer walls exactly on such boundaries, so that happens along
  // the volume's faces: 331 of 25,944 occupied voxels (1.3 %) here.
  Scene scene = loadDefaultScene();
  auto volumes = [&](const char* voxelizer) {
    Settings settings;
    applySetting(settings, "voxel.resolution=64");
    applySetting(settings, "voxel.conservative=geometry-shader");
    applySetting(settings, std::string("voxel.voxelizer=") + voxelizer);
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), 8, 8);
    const FrameResources& r = renderer.resources();
    return std::array<std::vector<uint32_t>, 3>{readVolume(r.texture(Res::voxelAlbedo)),
                                                readVolume(r.texture(Res::voxelNormal)),
                                                readVolume(r.texture(Res::voxelEmission))};
  };
  auto raster = volumes("rasterizer"), compute = volumes("compute");
  for (int volume = 0; volume < 3; ++volume) {
    SCOPED_TRACE(volume);
    const auto &a = raster[static_cast<size_t>(volume)], &b = compute[static_cast<size_t>(volume)];
    ASSERT_EQ(a.size(), b.size());
    size_t occupied = 0, differ = 0, otherCounts = 0, far = 0;
    for (size_t i = 0; i < a.size(); ++i) {
      bool oa = a[i] >> 24, ob = b[i] >> 24;
      occupied += oa;
      differ += oa != ob;
      if (!oa || !ob) continue;
      if ((a[i] >> 24) != (b[i] >> 24)) {
        ++otherCounts;
        continue;
      }
      for (int channel = 0; channel < 3; ++channel)
        far += std::abs(int((a[i] >> (8 * channel)) & 255u) - int((b[i] >> (8 * channel)) & 255u)) > 2;
    }
    EXPECT_GT(occupied, 1000u);
    EXPECT_EQ(differ, 0u) << "voxels occupied by one voxelizer and not the other";
    EXPECT_EQ(far, 0u) << "channels more than two steps apart";
    EXPECT_LT(otherCounts * 50, occupied) << "voxels that took another number of triangles";
  }
}

TEST_F(VoxelTest, GroupAveragesGiveEachVoxelTheMeanOfItsTriangles) {
  // One draw of 2,000 small triangles of random orientation: 1,500 crowded into a 3x3x3 block of a 32^3 volume (so a
  // work group of 64 triangles writes each of its voxels many times) and 500 spread over the volume (so 64 slots
  // overflow into the direct path). Each voxel's stored normal against the CPU mean of n * 0.5 + 0.5 over the
  // triangles the reference overlap test puts in it, with group averages off, on with 64 slots and with 256.
  const int resolution = 32;
  const double voxel = 1.0 / resolution;
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto point = [&] { return glm::dvec3(unit(random), unit(random), unit(random)); };
  std::vector<std::array<glm::vec3, 3>> triangles;
  for (int i = 0; i < 2000; ++i) {
    glm::dvec3 p = i < 1500 ? (6.0 + 3.0 * point()) * voxel : 0.05 + 0.9 * point();
    glm::dvec3 d1 = (point() - 0.5) * 0.8 * voxel, d2 = (point() - 0.5) * 0.8 * voxel;
    triangles.push_back({glm::vec3(p), glm::vec3(p + d1), glm::vec3(p + d2)});
  }
  // The reference: per voxel, how many triangles overlap it and the sum of their n * 0.5 + 0.5 in 8-bit steps.
  std::map<std::array<int, 3>, std::pair<int, glm::dvec3>> reference;
  for (const auto& t : triangles) {
    glm::dvec3 a(t[0]), b(t[1]), c(t[2]);
    glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (const auto& v : referenceVoxels({{a, b, c}}, resolution)) {
      auto& [count, sum] = reference[v];
      ++count;
      sum += (n * 0.5 + 0.5) * 255.0;
    }
  }
  size_t crowded = 0;
  for (const auto& [v, entry] : reference) crowded += entry.first >= 32;
  EXPECT_GT(crowded, 20u) << "voxels written by at least 32 triangles";

  for (int slots : {0, 64, 256}) {
    SCOPED_TRACE("slots " + std::to_string(slots));
    test::SceneBuilder builder;
    Material white;
    builder.addTriangles(triangles, builder.addMaterial(white));
    Scene scene = builder.build();
    Settings settings;
    applySetting(settings, "voxel.resolution=32");
    applySetting(settings, "voxel.volumeSize=1");
    applySetting(settings, "voxel.volumeCenter=[0.5, 0.5, 0.5]");
    applySetting(settings, "voxel.voxelizer=compute");
    applySetting(settings, "voxel.groupAverageSlots=" + std::to_string(slots));
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, -1, 1.0f), 8, 8);
    std::vector<uint32_t> normals = readVolume(renderer.resources().texture(Res::voxelNormal));
    size_t otherCounts = 0, compared = 0, beyondBound = 0, crowdedCompared = 0;
    double worst = 0.0, sumError = 0.0, crowdedError = 0.0;
    for (const auto& [v, entry] : reference) {
      uint32_t stored = normals[(static_cast<size_t>(v[2]) * resolution + v[1]) * resolution + v[0]];
      if (int(stored >> 24) != std::min(entry.first, 255)) {
        ++otherCounts;
        continue;
      }
      ++compared;
      glm::dvec3 mean = entry.second / double(entry.first);
      // Every single write or merge rounds the stored mean to the nearest step (error <= 0.5), and the writes
      // after it shrink that error by k / n (k: the count after it, n: the final count), so the stored value is
      // within 0.5 * sum(k / n) <= (n + 1) / 4 steps of the mean, whatever the order. (+ 1/32: the group sums'
      // fixed point.)
      double bound = 0.25 * (entry.first + 1) + 1.0 / 32.0;
      for (int channel = 0; channel < 3; ++channel) {
        double error = std::abs(double((stored >> (8 * channel)) & 255u) - mean[channel]);
        worst = std::max(worst, error);
        sumError += error;
        beyondBound += error > bound;
        if (entry.first >= 32) crowdedError += error;
      }
      crowdedCompared += entry.first >= 32;
    }
    size_t occupied = 0;
    for (uint32_t bits : normals) occupied += (bits >> 24) != 0;
    // Voxels the reference leaves empty stay empty but for the overlap test's hair of extra width (a triangle
    // touching a voxel's face), and counts differ only there too.
    EXPECT_LE(occupied, reference.size() + reference.size() / 100);
    EXPECT_LE(otherCounts * 100, reference.size()) << "voxels with another count than the reference";
    EXPECT_EQ(beyondBound, 0u) << "channels beyond the rounding bound";
    // On average the roundings of either sign cancel. Model: n roundings uniform in +-0.5, the k-th shrunk by k / n,
    // leave an error of standard deviation 0.17 sqrt(n) steps, a mean |error| of ~1.3 steps at n = 100 with one
    // write per triangle; merges round once per work group. Measured on llvmpipe, mean |error| over all voxels /
    // over those of 32 triangles or more: 0.29 / 1.22-1.38 steps with one write per triangle, 0.26 / 0.41-0.56 with
    // group averages. A wrong merge weight moves crowded voxels by tens of steps.
    double meanError = sumError / double(3 * compared), crowdedMean = crowdedError / double(3 * crowdedCompared);
    EXPECT_LE(meanError, 0.5) << "mean error in steps";
    EXPECT_LE(crowdedMean, slots == 0 ? 2.0 : 1.0) << "mean error in steps, voxels of 32 triangles or more";
    std::printf("slots %d: worst %.3f, mean %.3f, crowded mean %.3f steps over %zu voxels, %zu other counts\n", slots,
                worst, meanError, crowdedMean, compared, otherCounts);
  }
}

TEST_F(VoxelTest, UpdatePolicyRunsOnlyWhatChanged) {
  // The Cornell box lit by its point light alone: with emission, one fixed bounce already gathers once (the emitted
  // light's first bounce), which the second part below covers.
  Scene scene = loadDefaultScene();
  for (Material& m : scene.materials) m.emissiveFactor = glm::vec3(0.0f);
  Settings settings;
  applySetting(settings, "voxel.resolution=32");
  applySetting(settings, "voxel.feedback=false");  // fixed bounces first; the feedback's policy at the end
  Renderer renderer(scene, settings);
  CameraView view = sceneCamera(scene, 0, 1.0f);
  auto ran = [&](const char* pass) {
    const auto& passes = renderer.timers().passesThisFrame();
    return std::find(passes.begin(), passes.end(), pass) != passes.end();
  };
  renderer.render(view, 16, 16);  // first frame: everything
  EXPECT_TRUE(ran("voxelize") && ran("inject radiance") && ran("voxel mipmaps") && ran("cone tracing"));
  renderer.render(view, 16, 16);  // nothing changed: only cone tracing and the screen passes
  EXPECT_FALSE(ran("voxelize") || ran("inject radiance") || ran("voxel mipmaps") || ran("shadow maps"));
  EXPECT_TRUE(ran("cone tracing") && ran("visibility buffer") && ran("g-buffer resolve") && ran("deferred lighting"));
  renderer.invalidateLighting();  // a light changed: shadows, injection and mips again, no voxelization
  renderer.render(view, 16, 16);
  EXPECT_TRUE(ran("shadow maps") && ran("inject radiance") && ran("voxel mipmaps"));
  EXPECT_FALSE(ran("voxelize"));
  const VoxelCounters& c = renderer.voxels()->counters;
  EXPECT_EQ(c.voxelizations, 1u);
  EXPECT_EQ(c.injections, 2u);
  EXPECT_EQ(c.mipBuilds, 2u);
  EXPECT_EQ(c.coneTraces, 3u);
  // A cone setting: with one bounce only the cone tracing reads it; with two the per-voxel bounce traces the same
  // cones, so changing it re-runs the bounce, and the injection and mips before it (the bounce adds to the injected
  // radiance in place).
  settings.cone.stepFactor = 0.6f;
  renderer.setSettings(settings);
  renderer.render(view, 16, 16);
  EXPECT_FALSE(ran("inject radiance") || ran("voxel mipmaps"));
  settings.voxel.bounces = 2;
  renderer.setSettings(settings);
  renderer.render(view, 16, 16);
  EXPECT_TRUE(ran("inject radiance") && ran("voxel mipmaps") && ran("voxel bounce"));
  for (const char* change :
       {"cone.stepFactor=0.7", "cone.sceneBounds=true", "render.background=[0.1,0.2,0.3]", "voxel.mipFilter=box"}) {
    SCOPED_TRACE(change);
    applySetting(settings, change);
    renderer.setSettings(settings);
    renderer.render(view, 16, 16);
    EXPECT_TRUE(ran("inject radiance") && ran("voxel mipmaps") && ran("voxel bounce"));
    renderer.render(view, 16, 16);
    EXPECT_FALSE(ran("inject radiance") || ran("voxel mipmaps") || ran("voxel bounce"));
  }
  // What only the screen reads runs nothing of the volume's.
  applySetting(settings, "cone.indirectScale=2");
  renderer.setSettings(settings);
  renderer.render(view, 16, 16);
  EXPECT_FALSE(ran("voxelize") || ran("inject radiance") || ran("voxel mipmaps") || ran("voxel bounce"));
  EXPECT_EQ(c.voxelizations, 1u);
  // Feedback: injection once (it now adds the stored bounce light), then the bounce and the mips every frame until
  // settled, injection not again; settled, nothing of the volume's; a light change: all of it again, no voxelization.
  applySetting(settings, "voxel.feedback=true");
  renderer.setSettings(settings);
  renderer.render(view, 16, 16);
  EXPECT_TRUE(ran("inject radiance") && ran("voxel bounce") && ran("voxel mipmaps"));
  renderer.render(view, 16, 16);
  EXPECT_TRUE(ran("voxel bounce") && ran("voxel mipmaps"));
  EXPECT_FALSE(ran("inject radiance") || ran("voxelize"));
  EXPECT_GT(renderer.settle(view, 16, 16), 0);
  renderer.render(view, 16, 16);
  EXPECT_FALSE(ran("voxelize") || ran("inject radiance") || ran("voxel mipmaps") || ran("voxel bounce"));
  renderer.invalidateLighting();
  renderer.render(view, 16, 16);
  EXPECT_TRUE(ran("shadow maps") && ran("inject radiance") && ran("voxel bounce") && ran("voxel mipmaps"));
  EXPECT_FALSE(renderer.settled());
  EXPECT_EQ(c.voxelizations, 1u);
}

}  // namespace
}  // namespace lucent
