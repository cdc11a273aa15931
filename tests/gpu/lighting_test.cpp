// Deferred direct lighting against analytic answers: a Lambert+GGX plane under point, spot and directional lights
// seen through an orthographic camera, compared pixel by pixel with an independent CPU evaluation of the glTF BRDF
// and KHR_lights_punctual falloffs written here in double precision.
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

#include "gpu_test.h"
#include "reference/path_tracer.h"
#include "render/brdf_albedo.h"
#include "render/renderer.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"

namespace lucent {
namespace {

class LightingTest : public test::GpuTest {};

constexpr int kSize = 64;
constexpr double kPi = std::numbers::pi;

// glTF 2.0 Appendix B BRDF times cos, metallic 0, for unit vectors given as doubles.
double brdfCosine(glm::dvec3 n, glm::dvec3 v, glm::dvec3 l, double albedo, double roughness) {
  double nl = glm::dot(n, l), nv = glm::dot(n, v);
  if (nl <= 0) return 0;
  glm::dvec3 h = glm::normalize(l + v);
  double nh = glm::dot(n, h), vh = glm::dot(v, h);
  double a = roughness * roughness, a2 = a * a;
  double f = 0.04 + 0.96 * std::pow(1 - vh, 5);
  double d = a2 / (kPi * std::pow(nh * nh * (a2 - 1) + 1, 2));
  double vis = 0.5 / (nl * std::sqrt(nv * nv * (1 - a2) + a2) + nv * std::sqrt(nl * nl * (1 - a2) + a2));
  return ((1 - f) * albedo / kPi + f * d * vis) * nl;
}

// The white plane z = 0 spanning [-1, 1]^2, seen from +Z by an orthographic camera that it exactly fills.
test::SceneBuilder planeScene(float roughness) {
  test::SceneBuilder b;
  Material white;
  white.baseColorFactor = glm::vec4(1.0f);
  white.metallic = 0.0f;
  white.roughness = roughness;
  int m = b.addMaterial(white);
  b.addQuad({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, m);
  Camera ortho;
  ortho.perspective = false;
  ortho.xmag = ortho.ymag = 1.0f;
  ortho.znear = 0.1f;
  ortho.zfar = 10.0f;
  b.addCamera(ortho, {0, 0, 5}, {0, 0, 0});
  return b;
}

// World position of the centre of pixel (x, row) of the top-down image.
glm::dvec3 pixelPosition(int x, int row) {
  return {(x + 0.5) / kSize * 2.0 - 1.0, 1.0 - (row + 0.5) / kSize * 2.0, 0.0};
}

ImageRGBA32F render(const Scene& scene, Settings settings = {}) {
  settings.voxel.enabled = false;  // direct light only: the analytic answers have no bounce
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, 0, 1.0f), kSize, kSize);
  return renderer.readHdr();
}

// Compares red (the channels are equal) against `expected` everywhere `check` says.
template <class Expected, class Check>
void compare(const ImageRGBA32F& image, Expected expected, Check check, double relative, double absolute) {
  int compared = 0, bad = 0;
  for (int row = 0; row < kSize; ++row)
    for (int x = 0; x < kSize; ++x) {
      glm::dvec3 p = pixelPosition(x, row);
      if (!check(p)) continue;
      ++compared;
      double want = expected(p);
      double got = image.pixels[(static_cast<size_t>(row) * kSize + x) * 4];
      if (std::abs(got - want) > relative * want + absolute && bad++ < 5)
        ADD_FAILURE() << "pixel (" << x << ", " << row << ") at " << p.x << ", " << p.y << ": got " << got << ", want "
                      << want;
    }
  EXPECT_GT(compared, 20);  // the region is not empty
  EXPECT_EQ(bad, 0);
}

// The paths that read a material: the visibility buffer (compute and hardware rasterizers), the raster G-buffer and
// forward shading.
constexpr const char* kMaterialPaths[] = {"render.gbuffer=visibility", "render.rasterizer=hardware",
                                          "render.gbuffer=raster", "render.shading=forward"};

// Tolerance: the HDR target is RGBA16F (relative rounding 2^-11 = 0.05%), the normal is stored as two 16-bit
// octahedral coordinates (< 1e-4 rad); 0.3% covers both with margin.
constexpr double kRelative = 3e-3, kAbsolute = 1e-5;

TEST_F(LightingTest, ReferenceBrdfHasTheClosedFormAtNormalIncidence) {
  // N = L = V, roughness 1: F = 0.04, D = 1/pi, V = 1/4, so f cos = (0.96 / pi + 0.04 / (4 pi)).
  glm::dvec3 z(0, 0, 1);
  EXPECT_NEAR(brdfCosine(z, z, z, 1.0, 1.0), 0.96 / kPi + 0.01 / kPi, 1e-12);
}

TEST_F(LightingTest, PointLightInverseSquare) {
  test::SceneBuilder b = planeScene(1.0f);
  Light point;
  point.type = LightType::point;
  point.intensity = 3.0f;
  const glm::dvec3 lightPos(0.2, -0.1, 0.5);
  b.addLight(point, glm::vec3(lightPos), {0, 0, -1});
  ImageRGBA32F image = render(b.build());
  compare(
      image,
      [&](glm::dvec3 p) {
        glm::dvec3 toLight = lightPos - p;
        double d2 = glm::dot(toLight, toLight);
        return brdfCosine({0, 0, 1}, {0, 0, 1}, glm::normalize(toLight), 1.0, 1.0) * 3.0 / d2;
      },
      [](glm::dvec3) { return true; }, kRelative, kAbsolute);
}

TEST_F(LightingTest, SpotConeAndRangeWindowFollowKhrLightsPunctual) {
  test::SceneBuilder b = planeScene(0.5f);
  Light spot;
  spot.type = LightType::spot;
  spot.intensity = 5.0f;
  spot.color = {1, 1, 1};
  spot.range = 1.6f;
  spot.innerConeAngle = 0.3f;
  spot.outerConeAngle = 0.6f;
  const glm::dvec3 lightPos(0, 0, 1);
  b.addLight(spot, glm::vec3(lightPos), {0, 0, -1});
  Settings settings;
  settings.shadow.enabled = false;  // a spot over a lone plane casts nothing; keep the comparison to the falloffs
  ImageRGBA32F image = render(b.build(), settings);
  compare(
      image,
      [&](glm::dvec3 p) {
        glm::dvec3 toLight = lightPos - p;
        double d = glm::length(toLight);
        glm::dvec3 l = toLight / d;
        double cosOuter = std::cos(0.6), cosInner = std::cos(0.3);
        double cone = std::clamp((glm::dot(glm::dvec3(0, 0, -1), -l) - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
        double window = std::clamp(1.0 - std::pow(d / 1.6, 4), 0.0, 1.0);
        return brdfCosine({0, 0, 1}, {0, 0, 1}, l, 1.0, 0.5) * 5.0 * cone * cone * window * window / (d * d);
      },
      [](glm::dvec3) { return true; }, kRelative, kAbsolute);
  // Outside the outer cone (tan 0.6 = 0.684 m from the axis at 1 m) the plane is black.
  EXPECT_EQ(image.pixels[0], 0.0f);
}

TEST_F(LightingTest, DirectionalShadowFallsWhereTheOccluderProjects) {
  test::SceneBuilder b = planeScene(1.0f);
  // An occluder square x in [-0.8, -0.4], y in [-0.2, 0.2] at z = 0.5; light travelling along (1, 0, -1)/sqrt(2):
  // its shadow on z = 0 is the square shifted by +0.5 in x.
  Material grey;
  grey.metallic = 0.0f;
  b.addQuad({-0.6f, 0, 0.5f}, {0.2f, 0, 0}, {0, 0.2f, 0}, b.addMaterial(grey));
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 2.0f;
  const glm::dvec3 travel = glm::normalize(glm::dvec3(1, 0, -1));
  b.addLight(sun, {0, 0, 3}, glm::vec3(travel));
  ImageRGBA32F image = render(b.build());
  const double margin = 3.0 * 2.0 / kSize;  // PCF radius, normal offset and texel snapping blur about 3 pixels
  auto inside = [](glm::dvec3 p, double x0, double x1, double y0, double y1, double m) {
    return p.x > x0 - m && p.x < x1 + m && p.y > y0 - m && p.y < y1 + m;
  };
  compare(
      image, [](glm::dvec3) { return 0.0; }, [&](glm::dvec3 p) { return inside(p, -0.3, 0.1, -0.2, 0.2, -margin); },
      0.0, 1e-6);
  compare(
      image,
      [&](glm::dvec3) {
        return brdfCosine({0, 0, 1}, {0, 0, 1}, -travel, 1.0, 1.0) * 2.0;
      },
      [&](glm::dvec3 p) {
        return !inside(p, -0.3, 0.1, -0.2, 0.2, margin) && !inside(p, -0.8, -0.4, -0.2, 0.2, margin);
      },
      kRelative, kAbsolute);
}

TEST_F(LightingTest, PointLightCubeShadow) {
  test::SceneBuilder b = planeScene(1.0f);
  // Occluder [-0.2, 0.2]^2 at z = 0.5 under a point light at z = 0.75: its shadow is [-0.6, 0.6]^2 on z = 0. The
  // lit plane beyond |x| = 0.75 is seen through the cube's side faces, so face selection is exercised too.
  Material grey;
  grey.metallic = 0.0f;
  b.addQuad({0, 0, 0.5f}, {0.2f, 0, 0}, {0, 0.2f, 0}, b.addMaterial(grey));
  Light point;
  point.type = LightType::point;
  point.intensity = 1.5f;
  const glm::dvec3 lightPos(0, 0, 0.75);
  b.addLight(point, glm::vec3(lightPos), {0, 0, -1});
  ImageRGBA32F image = render(b.build());
  const double margin = 3.0 * 2.0 / kSize;
  auto chebyshev = [](glm::dvec3 p) { return std::max(std::abs(p.x), std::abs(p.y)); };
  compare(
      image, [](glm::dvec3) { return 0.0; },
      [&](glm::dvec3 p) { return chebyshev(p) > 0.2 + margin && chebyshev(p) < 0.6 - margin; }, 0.0, 1e-6);
  compare(
      image,
      [&](glm::dvec3 p) {
        glm::dvec3 toLight = lightPos - p;
        return brdfCosine({0, 0, 1}, {0, 0, 1}, glm::normalize(toLight), 1.0, 1.0) * 1.5 / glm::dot(toLight, toLight);
      },
      [&](glm::dvec3 p) { return chebyshev(p) > 0.6 + margin; }, kRelative, kAbsolute);
}

TEST_F(LightingTest, DebugViewsShowTheGBuffer) {
  test::SceneBuilder b = planeScene(0.25f);
  Settings settings;
  settings.render.debugView = DebugView::normal;
  ImageRGBA32F normal = render(b.build(), settings);
  settings.render.debugView = DebugView::roughness;
  ImageRGBA32F roughness = render(b.build(), settings);
  settings.render.debugView = DebugView::albedo;
  ImageRGBA32F albedo = render(b.build(), settings);
  size_t centre = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  EXPECT_NEAR(normal.pixels[centre + 0], 0.5f, 1e-3f);
  EXPECT_NEAR(normal.pixels[centre + 1], 0.5f, 1e-3f);
  EXPECT_NEAR(normal.pixels[centre + 2], 1.0f, 1e-3f);
  EXPECT_NEAR(roughness.pixels[centre], 0.25f, 1e-3f);  // 16-bit unorm storage, half-float output
  EXPECT_NEAR(albedo.pixels[centre], 1.0f, 1e-3f);
}

TEST_F(LightingTest, ATextureLargerThanTheDriverAllowsIsHalvedUntilItFits) {
  // One texel wider than GL_MAX_TEXTURE_SIZE: glTexStorage2D would refuse it (GL_INVALID_VALUE, a failed test).
  GLint limit = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  test::SceneBuilder b = planeScene(1.0f);
  Image wide{"wide", limit + 1, 4, {}};
  wide.rgba.resize(static_cast<size_t>(wide.width) * wide.height * 4);
  for (size_t i = 0; i < wide.rgba.size(); i += 4) wide.rgba[i + 1] = wide.rgba[i + 3] = 255;  // opaque green
  b.scene.images.push_back(wide);
  b.scene.materials[0].baseColor = TextureRef{0, -1};
  Settings settings;
  settings.render.debugView = DebugView::albedo;
  ImageRGBA32F albedo = render(b.build(), settings);
  size_t centre = (static_cast<size_t>(kSize / 2) * kSize + kSize / 2) * 4;
  EXPECT_NEAR(albedo.pixels[centre + 0], 0.0f, 1e-3f);
  EXPECT_NEAR(albedo.pixels[centre + 1], 1.0f, 1e-3f);
}

// KHR_texture_transform, on the GPU: a 2x1 texture (red, green) rotated a quarter turn (u' = v, v' = -u) lies across
// the plane's height, red above and green below; the opposite rotation would put green above. lib/common.glsl's
// materialUv applies the same rows that TextureRef::transformUv gives the reference tracer.
TEST_F(LightingTest, ATextureTransformMovesWhereTheTextureIsRead) {
  test::SceneBuilder b = planeScene(1.0f);
  Image stripes{"stripes", 2, 1, {255, 0, 0, 255, 0, 255, 0, 255}};
  b.scene.images.push_back(stripes);
  SamplerDesc nearest;
  nearest.magFilter = Filter::nearest;
  nearest.minFilter = Filter::nearest;
  nearest.mipmaps = false;
  nearest.maxAnisotropy = 1.0f;
  b.scene.samplers.push_back(nearest);
  TextureRef ref{0, 0};
  ref.uvRow0 = glm::vec3(0, 1, 0);  // rotation pi/2: [[cos, sin, 0], [-sin, cos, 0]]
  ref.uvRow1 = glm::vec3(-1, 0, 0);
  b.scene.materials[0].baseColor = ref;
  Settings settings;
  settings.render.debugView = DebugView::albedo;
  ImageRGBA32F albedo = render(b.build(), settings);
  auto at = [&](int x, int y) { return &albedo.pixels[(static_cast<size_t>(y) * kSize + static_cast<size_t>(x)) * 4]; };
  for (int x : {kSize / 4, kSize / 2, 3 * kSize / 4}) {
    EXPECT_NEAR(at(x, kSize / 4)[0], 1.0f, 1e-3f) << x;  // top: red
    EXPECT_NEAR(at(x, kSize / 4)[1], 0.0f, 1e-3f) << x;
    EXPECT_NEAR(at(x, 3 * kSize / 4)[0], 0.0f, 1e-3f) << x;  // bottom: green
    EXPECT_NEAR(at(x, 3 * kSize / 4)[1], 1.0f, 1e-3f) << x;
  }
}

// TEXCOORD_1: each material slot reads the texcoord set its texture info names. Scene A's plane has the quad's own
// texcoords as TEXCOORD_0, (u, v) = ((x + 1) / 2, (1 - y) / 2), and the same swapped, (v, u), as TEXCOORD_1; its base
// colour (a 2x1 texture, red then green, nearest) reads TEXCOORD_1 and its emission (blue then black) TEXCOORD_0. So
// the albedo is red above the middle and green below, and the emission blue on the left. Scene B holds the two sets
// the other way round and its slots name the other set: every path must render the two scenes alike (the same
// values reach the same arithmetic: equal to the bit), both voxelizers store the same voxels, and the reference tracer
// renders them alike.
TEST_F(LightingTest, EachTextureReadsTheTexcoordSetItsMaterialNames) {
  auto sceneWithSets = [](bool swapped, bool masked = false) {
    test::SceneBuilder b = planeScene(1.0f);
    SamplerDesc nearest;
    nearest.magFilter = nearest.minFilter = Filter::nearest;
    nearest.mipmaps = false;
    nearest.maxAnisotropy = 1.0f;
    b.scene.samplers.push_back(nearest);
    b.scene.images.push_back(
        Image{"red, green", 2, 1, {255, 0, 0, 255, 0, 255, 0, masked ? uint8_t{0} : uint8_t{255}}});
    b.scene.images.push_back(Image{"blue, black", 2, 1, {0, 0, 255, 255, 0, 0, 0, 255}});
    Material& m = b.scene.materials[0];
    m.baseColor = TextureRef{0, 0};
    m.emissive = TextureRef{1, 0};
    m.emissiveFactor = glm::vec3(0.5f);
    m.baseColor.texCoord = swapped ? 0 : 1;
    m.emissive.texCoord = swapped ? 1 : 0;
    if (masked) {  // the green half cut away, over a white floor that the rest shadows
      m.alphaMode = AlphaMode::mask;
      b.addQuad({0, 0, -0.5f}, {2, 0, 0}, {0, 2, 0}, b.addMaterial(Material{}));
    }
    Light sun;
    sun.type = LightType::directional;
    sun.intensity = 2.0f;
    b.addLight(sun, {0.3f, 0.2f, 1}, {0, 0, -1});
    Scene scene = b.build();
    for (Vertex& v : scene.vertices) {
      glm::vec2 own = v.texcoord, other(own.y, own.x);
      v.texcoord = swapped ? other : own;
      scene.texcoords1.push_back(swapped ? own : other);
    }
    return scene;
  };
  Scene a = sceneWithSets(false), b = sceneWithSets(true);
  for (const char* path : kMaterialPaths) {
    SCOPED_TRACE(path);
    Settings settings;
    applySetting(settings, path);
    settings.render.debugView = DebugView::albedo;
    ImageRGBA32F albedo = render(a, settings);
    for (int x : {kSize / 4, 3 * kSize / 4}) {
      const float* top = &albedo.pixels[(static_cast<size_t>(kSize / 4) * kSize + x) * 4];
      const float* bottom = &albedo.pixels[(static_cast<size_t>(3 * kSize / 4) * kSize + x) * 4];
      EXPECT_NEAR(top[0], 1.0f, 1e-3f) << x;  // above the middle: red
      EXPECT_NEAR(top[1], 0.0f, 1e-3f) << x;
      EXPECT_NEAR(bottom[0], 0.0f, 1e-3f) << x;  // below: green
      EXPECT_NEAR(bottom[1], 1.0f, 1e-3f) << x;
    }
    settings.render.debugView = DebugView::final;
    settings.voxel.enabled = true;
    Renderer ra(a, settings), rb(b, settings);
    ra.render(sceneCamera(a, 0, 1.0f), kSize, kSize);
    rb.render(sceneCamera(b, 0, 1.0f), kSize, kSize);
    ImageRGBA32F ia = ra.readHdr(), ib = rb.readHdr();
    const float* left = &ia.pixels[(static_cast<size_t>(kSize / 4) * kSize + kSize / 4) * 4];
    const float* right = &ia.pixels[(static_cast<size_t>(kSize / 4) * kSize + 3 * kSize / 4) * 4];
    EXPECT_NEAR(left[2] - right[2], 0.5f, 0.01f);  // the emission's blue on the left only (both red above)
    EXPECT_EQ(ia.pixels, ib.pixels);
  }
  // Alpha-masked, the cut follows the base colour's set in every pass that tests alpha: the visibility buffer
  // (compute and hardware rasterizers), the depth pre-pass (forward), the G-buffer and the shadow map (the floor seen
  // through the cut is lit or shadowed by what is left).
  Scene maskedA = sceneWithSets(false, true), maskedB = sceneWithSets(true, true);
  for (const char* path : kMaterialPaths) {
    SCOPED_TRACE(std::string("masked, ") + path);
    Settings settings;
    applySetting(settings, path);
    ImageRGBA32F ia = render(maskedA, settings), ib = render(maskedB, settings);
    EXPECT_EQ(ia.pixels, ib.pixels);
    const float* top = &ia.pixels[(static_cast<size_t>(kSize / 4) * kSize + kSize / 2) * 4];
    const float* bottom = &ia.pixels[(static_cast<size_t>(3 * kSize / 4) * kSize + kSize / 2) * 4];
    EXPECT_LT(top[1], 0.1f * top[0]);                              // the red half stays
    EXPECT_NEAR(bottom[0], bottom[1], 0.02f * bottom[0] + 1e-4f);  // the white floor shows through the cut
  }
  for (const char* voxelizer : {"rasterizer", "compute"}) {
    SCOPED_TRACE(voxelizer);
    Settings settings;
    applySetting(settings, std::string("voxel.voxelizer=") + voxelizer);
    applySetting(settings, "voxel.resolution=32");
    auto volumes = [&](const Scene& scene) {
      Renderer renderer(scene, settings);
      renderer.render(sceneCamera(scene, 0, 1.0f), 8, 8);
      std::vector<std::vector<uint32_t>> out;
      for (Res res : {Res::voxelAlbedo, Res::voxelEmission}) {
        const gl::Texture& texture = renderer.resources().texture(res);
        const auto& d = texture.desc();
        std::vector<uint32_t> data(static_cast<size_t>(d.width) * d.height * d.depth);
        glGetTextureImage(texture.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, static_cast<GLsizei>(data.size() * 4),
                          data.data());
        out.push_back(std::move(data));
      }
      return out;
    };
    auto va = volumes(a), vb = volumes(b);
    size_t occupied = 0;
    for (uint32_t v : va[0]) occupied += (v >> 24) != 0;
    EXPECT_GT(occupied, 100u);
    if (std::string(voxelizer) == "rasterizer") {
      EXPECT_EQ(va, vb);
    } else {
      // The compute voxelizer's averages depend on the order its work groups' atomics land in (docs/ACCURACY.md,
      // "Voxel storage"): each 8-bit channel within one step.
      for (size_t k = 0; k < 2; ++k)
        for (size_t i = 0; i < va[k].size(); ++i)
          for (int c = 0; c < 3; ++c) {
            int x = static_cast<int>((va[k][i] >> (8 * c)) & 255u), y = static_cast<int>((vb[k][i] >> (8 * c)) & 255u);
            ASSERT_LE(std::abs(x - y), 1) << "volume " << k << " voxel " << i << " channel " << c;
          }
    }
  }
  ReferenceOptions o;
  o.width = o.height = kSize;
  o.samplesPerPixel = 1;
  o.bounces = 0;
  o.jitter = false;
  ReferenceResult ra = PathTracer(a).render(sceneCamera(a, 0, 1.0f), o);
  ReferenceResult rb = PathTracer(b).render(sceneCamera(b, 0, 1.0f), o);
  EXPECT_EQ(ra.image.pixels, rb.image.pixels);
  const float* top = &ra.image.pixels[(static_cast<size_t>(kSize / 4) * kSize + 3 * kSize / 4) * 4];
  const float* bottom = &ra.image.pixels[(static_cast<size_t>(3 * kSize / 4) * kSize + 3 * kSize / 4) * 4];
  // Red above, lit by the sun, and green below; the other channel holds only the specular reflection (F0 0.04).
  EXPECT_GT(top[0], 0.1f);
  EXPECT_LT(top[1], 0.1f * top[0]);
  EXPECT_GT(bottom[1], 0.1f);
  EXPECT_LT(bottom[0], 0.1f * bottom[1]);
}

// COLOR_0 multiplies the base colour in every path that reads a material. The colour is an affine function of the
// position (red rising along x, green along y), so any triangulation interpolates it to the same function at every
// pixel: the G-buffer's albedo there is that function times the base colour, from the visibility buffer (compute
// and hardware rasterizers), the raster G-buffer and forward shading. Lit by an overhead sun, the image matches the
// reference tracer's, which reads the same colours (RGBA8, as the GPU does).
TEST_F(LightingTest, VertexColoursMultiplyTheBaseColourInEveryPathAndInTheReference) {
  test::SceneBuilder b = planeScene(1.0f);
  b.scene.materials[0].baseColorFactor = glm::vec4(1.0f, 1.0f, 0.5f, 1.0f);
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 2.0f;
  b.addLight(sun, {0, 0, 1}, {0, 0, -1});
  Scene scene = b.build();
  auto colorAt = [](glm::dvec3 p) { return glm::dvec3(0.5 + 0.5 * p.x, 0.5 + 0.5 * p.y, 0.8); };
  for (const Vertex& v : scene.vertices) {
    glm::dvec3 c = colorAt(glm::dvec3(v.position));
    uint32_t packed = 0xff000000u;
    for (int k = 0; k < 3; ++k) packed |= static_cast<uint32_t>(std::lround(c[k] * 255.0)) << (8 * k);
    scene.colors.push_back(packed);
  }
  for (const char* path : kMaterialPaths) {
    SCOPED_TRACE(path);
    Settings settings;
    applySetting(settings, path);
    settings.render.debugView = DebugView::albedo;
    ImageRGBA32F albedo = render(scene, settings);
    for (int row : {kSize / 8, kSize / 2, 7 * kSize / 8})
      for (int x : {kSize / 8, kSize / 2, 7 * kSize / 8}) {
        glm::dvec3 want = colorAt(pixelPosition(x, row)) * glm::dvec3(1.0, 1.0, 0.5);
        const float* got = &albedo.pixels[(static_cast<size_t>(row) * kSize + x) * 4];
        // 8-bit vertex colours and the G-buffer's 8-bit sRGB albedo: within 1 % of full scale.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 0.01) << x << ", " << row << " channel " << c;
      }
  }
  ImageRGBA32F lit = render(scene);
  PathTracer tracer(scene);
  ReferenceOptions o;
  o.width = o.height = kSize;
  o.samplesPerPixel = 1;
  o.bounces = 0;
  o.jitter = false;  // direct sunlight through pixel centres: no noise
  ReferenceResult reference = tracer.render(sceneCamera(scene, 0, 1.0f), o);
  // The G-buffer keeps the albedo as 8-bit sRGB: one step of it (the GL's sRGB encoding need not round to nearest:
  // llvmpipe's is off by more than half a step), in linear terms at that albedo (the slope of the sRGB decoding
  // there), bounds the GPU's difference, plus the HDR target's half-float rounding.
  auto step = [](double linear) {
    double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
    double slope = s <= 0.04045 ? 1.0 / 12.92 : 2.4 / 1.055 * std::pow((s + 0.055) / 1.055, 1.4);
    return slope / 255.0;
  };
  for (int row = 0; row < kSize; ++row)
    for (int x = 0; x < kSize; ++x) {
      glm::dvec3 albedo = colorAt(pixelPosition(x, row)) * glm::dvec3(1.0, 1.0, 0.5);
      size_t i = (static_cast<size_t>(row) * kSize + x) * 4;
      for (int c = 0; c < 3; ++c) {
        double want = reference.image.pixels[i + c];
        EXPECT_NEAR(lit.pixels[i + c], want, want * (step(albedo[c]) / albedo[c] + 1e-3) + 1e-5)
            << x << ", " << row << " channel " << c;
      }
    }
}

// KHR_materials_unlit, through the loader: the plane z = 0 over [-1, 1]^2 (unlit, base colour (0.2, 0.5, 0.8)) under
// a 5-lux sun along -Z, seen by an orthographic camera from +Z that it fills. Every pixel is the base colour: the
// surface reflects nothing (black and metallic; at normal incidence Schlick's Fresnel term is exactly 0), with GI on
// or off, in the deferred and the forward path and in the reference tracer. Tolerances: the HDR target's half-float
// rounding (2^-11 relative); the deferred path keeps emission in the G-buffer's R11F_G11F_B10F, whose 6-bit (red,
// green) and 5-bit (blue) mantissas are one step of 2^-6 and 2^-5 relative where the conversion truncates.
TEST_F(LightingTest, AnUnlitSurfaceShowsItsBaseColourUnderAnyLightAndInTheReference) {
  auto dir = test::outputDir("unlit_plane");
  const float positions[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  std::string bin(sizeof positions + sizeof indices, '\0');
  std::memcpy(bin.data(), positions, sizeof positions);
  std::memcpy(bin.data() + sizeof positions, indices, sizeof indices);
  std::ofstream(dir / "quad.bin", std::ios::binary) << bin;
  std::ofstream(dir / "unlit.gltf") << R"({"asset": {"version": "2.0"},
    "extensionsUsed": ["KHR_materials_unlit", "KHR_lights_punctual"], "extensionsRequired": ["KHR_materials_unlit"],
    "buffers": [{"uri": "quad.bin", "byteLength": 60}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                  {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
    "materials": [{"pbrMetallicRoughness": {"baseColorFactor": [0.2, 0.5, 0.8, 1.0], "metallicFactor": 0.0,
                   "roughnessFactor": 0.3}, "extensions": {"KHR_materials_unlit": {}}}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
    "cameras": [{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0.1, "zfar": 10}}],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "directional", "intensity": 5.0}]}},
    "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 5]},
              {"translation": [0, 0, 2], "extensions": {"KHR_lights_punctual": {"light": 0}}}],
    "scenes": [{"nodes": [0, 1, 2]}], "scene": 0})";
  Scene scene = loadGltf(dir / "unlit.gltf");
  const double want[3] = {0.2, 0.5, 0.8};
  const double halfFloat[3] = {1.0 / 2048, 1.0 / 2048, 1.0 / 2048}, gbuffer[3] = {1.0 / 64, 1.0 / 64, 1.0 / 32};
  auto check = [&](const ImageRGBA32F& image, const char* what, const double* relative) {
    int bad = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4)
      for (int c = 0; c < 3; ++c)
        if (std::abs(image.pixels[i + c] - want[c]) > want[c] * (relative[c] + 1.0 / 2048) + 1e-6 && bad++ < 5)
          ADD_FAILURE() << what << ": pixel " << i / 4 << " channel " << c << " is " << image.pixels[i + c];
  };
  check(render(scene), "deferred, no GI", gbuffer);
  for (const char* path : {"render.shading=deferred", "render.shading=forward"}) {
    Settings settings;  // the defaults: GI on
    applySetting(settings, path);
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), kSize, kSize);
    check(renderer.readHdr(), path, settings.render.shading == ShadingPath::forward ? halfFloat : gbuffer);
  }
  PathTracer tracer(scene);
  ReferenceOptions o;
  o.width = o.height = kSize;
  o.samplesPerPixel = 4;
  o.bounces = 4;
  check(tracer.render(sceneCamera(scene, 0, 1.0f), o).image, "reference", halfFloat);
}

TEST_F(LightingTest, HugeIntensityStaysFiniteAndEmptyScenesRender) {
  test::SceneBuilder b = planeScene(1.0f);
  Light point;
  point.intensity = 1e30f;
  b.addLight(point, {0, 0, 1e-4f}, {0, 0, -1});  // a light almost touching the surface
  ImageRGBA32F image = render(b.build());
  for (float v : image.pixels) EXPECT_TRUE(std::isfinite(v));

  test::SceneBuilder empty;
  Settings settings;
  settings.voxel.enabled = false;
  settings.render.background = {0.25f, 0.5f, 1.0f};
  Scene scene = empty.build();
  Renderer renderer(scene, settings);
  renderer.render(sceneCamera(scene, -1, 1.0f), 16, 16);
  ImageRGBA32F sky = renderer.readHdr();
  EXPECT_EQ(sky.pixels[0], 0.25f);
  EXPECT_EQ(sky.pixels[1], 0.5f);
  EXPECT_EQ(sky.pixels[2], 1.0f);
}

// Environment maps (Scene::environment, glsl/shared/environment.h). An equirectangular map 64 x 32 whose upper
// half (rows 0-15: elevations above the horizon) holds `top` and lower half `bottom`.
Environment twoToneEnvironment(glm::vec3 top, glm::vec3 bottom) {
  Environment e;
  e.name = "two-tone";
  e.width = 64;
  e.height = 32;
  for (int row = 0; row < e.height; ++row)
    for (int x = 0; x < e.width; ++x) {
      glm::vec3 c = row < e.height / 2 ? top : bottom;
      e.rgb.insert(e.rgb.end(), {c.x, c.y, c.z});
    }
  return e;
}

// A white Lambert floor (albedo 0.5) 6 x 4 m at y = -1 in front of a camera at the origin looking along -Z: the
// image's lower part sees the floor, its upper part the sky.
Scene environmentFloorScene(float roughness = 1.0f) {
  test::SceneBuilder b;
  Material white;
  white.baseColorFactor = {0.5f, 0.5f, 0.5f, 1.0f};
  white.metallic = 0.0f;
  white.roughness = roughness;
  b.addQuad({0, -1, -4}, {0, 0, 2}, {3, 0, 0}, b.addMaterial(white));  // faces +Y
  Camera camera;
  camera.yfov = 1.2f;
  camera.znear = 0.05f;
  camera.zfar = 50.0f;
  b.addCamera(camera, {0, 0, 0}, {0, 0, -1});
  return b.build();
}

// The elevation (radians above the horizon) of the view ray through the centre of row `row` of an image `rows` high
// from environmentFloorScene's camera.
double rowElevation(int row, int rows) { return std::atan((1.0 - 2.0 * (row + 0.5) / rows) * std::tan(0.6)); }

// A map of one radiance everywhere lights the scene exactly as render.background of that radiance does: in the sky
// pixels, through the cones that leave the volume and in the bounce light, deferred and forward. The values are
// exact in the map's half floats, and a constant's mipmaps are that constant, so the images agree to the last bit
// but for the frame's own rounding.
TEST_F(LightingTest, AUniformEnvironmentLightsTheSceneAsTheSameBackgroundDoes) {
  const glm::vec3 c(0.5f, 0.25f, 0.75f);
  for (ShadingPath shading : {ShadingPath::deferred, ShadingPath::forward}) {
    SCOPED_TRACE(shading == ShadingPath::deferred ? "deferred" : "forward");
    Settings settings;
    settings.voxel.resolution = 32;
    settings.render.shading = shading;
    Scene constant = environmentFloorScene();
    settings.render.background = c;
    Renderer withBackground(constant, settings);
    withBackground.render(sceneCamera(constant, 0, 1.0f), kSize, kSize);
    ImageRGBA32F expected = withBackground.readHdr();

    Scene mapped = environmentFloorScene();
    setEnvironment(mapped, twoToneEnvironment(c, c));
    settings.render.background = glm::vec3(0.0f);
    Renderer withMap(mapped, settings);
    withMap.render(sceneCamera(mapped, 0, 1.0f), kSize, kSize);
    ImageRGBA32F got = withMap.readHdr();
    ASSERT_EQ(got.pixels.size(), expected.pixels.size());
    double worst = 0.0, floorMean = 0.0;
    for (size_t i = 0; i < got.pixels.size(); ++i) {
      worst = std::max(worst, std::abs(double(got.pixels[i]) - expected.pixels[i]) / (expected.pixels[i] + 1e-3));
      if (i % 4 == 0 && i / 4 >= static_cast<size_t>(kSize * kSize * 3 / 4)) floorMean += got.pixels[i];
    }
    EXPECT_LT(worst, 2e-3);     // half-float rounding of the frame (2^-11) twice
    EXPECT_GT(floorMean, 0.0);  // the floor is lit by the sky
  }
}

// The reference tracer: a ray that leaves the scene sees the map along its direction; a Lambert floor under a sky of
// radiance T over the horizon and B below it, with nothing else around, reflects albedo x T (its upper hemisphere
// is all sky: irradiance pi T). Only directions within half a map row (2.8 degrees) of the horizon blend the two
// (bilinear filtering), a cosine-weighted share of sin^2(2.8 deg) = 0.24 %.
TEST_F(LightingTest, TheReferenceSeesTheEnvironmentAlongEveryRayThatLeaves) {
  Scene scene = environmentFloorScene();
  const glm::vec3 top(0.8f, 0.9f, 1.0f), bottom(0.1f, 0.05f, 0.02f);
  setEnvironment(scene, twoToneEnvironment(top, bottom));
  PathTracer tracer(scene);
  ReferenceOptions o;
  o.width = o.height = kSize;
  o.samplesPerPixel = 1024;  // a sample within the horizon's blend costs up to 1.4 % of a 64-sample pixel
  o.jitter = false;
  o.lambertOnly = true;
  // BSDF sampling alone: cosine-weighted directions under a sky of one radiance give that radiance exactly, which the
  // tolerance below is made for; the map's light sampling (weighted against them, on by default) brings 1 % of noise
  // to a 1024-sample pixel here, and ReferenceDirect.EnvironmentSamplingFindsASmallBrightSunAndStaysUnbiased checks it.
  o.environmentSampling = false;
  ReferenceResult reference = tracer.render(sceneCamera(scene, 0, 1.0f), o);
  int sky = 0, floor = 0;
  for (int row = 0; row < kSize; ++row) {
    double elevation = rowElevation(row, kSize);
    const float* p = &reference.image.pixels[(static_cast<size_t>(row) * kSize + kSize / 2) * 4];
    if (elevation > 0.1) {  // the sky, well above the horizon row's blend
      ++sky;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], top[c], 1e-5) << "row " << row;
    } else if (elevation < -0.22 && elevation > -0.42) {  // the floor: from atan(1/2) down (2 m) to atan(1/6) (6 m)
      ++floor;
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], 0.5f * top[c], 0.5f * top[c] * 0.004f) << "row " << row;
    }
  }
  EXPECT_GT(sky, 10);
  EXPECT_GT(floor, 5);
}

// The cone tracer against that answer, for the glTF BRDF the raster shades with: T times the floor's directional
// albedo at each row's view angle (brdfAlbedoTerms; roughness 1, base colour 0.5). The floor's cones that leave the
// volume read the map at their footprint's mip level, whose texels near the horizon blend in the dark ground (a
// wide cone's level of a 64 x 32 map is a few texels high), and see a little of the floor's own voxels, so the
// floor reads 16 % under it on llvmpipe (0.381 / 0.379 against 0.4545; with Schlick's F at N.V weighting the cones'
// light, 10 % under: that over-weighting hid part of the cones' loss), bounded here at 20 % and never above it. Sky
// pixels show the map along their ray, deferred and forward.
TEST_F(LightingTest, ConesThatLeaveTheVolumeSeeTheEnvironmentAndSkyPixelsShowIt) {
  Scene scene = environmentFloorScene();
  const glm::vec3 top(0.8f, 0.9f, 1.0f), bottom(0.1f, 0.05f, 0.02f);
  setEnvironment(scene, twoToneEnvironment(top, bottom));
  for (ShadingPath shading : {ShadingPath::deferred, ShadingPath::forward}) {
    SCOPED_TRACE(shading == ShadingPath::deferred ? "deferred" : "forward");
    Settings settings;
    settings.voxel.resolution = 32;
    settings.render.shading = shading;
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), kSize, kSize);
    ImageRGBA32F image = renderer.readHdr();
    double floorSum = 0.0, wantSum = 0.0;
    int floorPixels = 0;
    for (int row = 0; row < kSize; ++row) {
      double elevation = rowElevation(row, kSize);
      const float* p = &image.pixels[(static_cast<size_t>(row) * kSize + kSize / 2) * 4];
      if (elevation > 0.1) {
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], top[c], top[c] * 2e-3) << "row " << row;
      }
      if (elevation < -0.22 && elevation > -0.42) {
        glm::vec3 terms = brdfAlbedoTerms(static_cast<float>(std::sin(-elevation)), 1.0f, 64), f0(0.04f);
        floorSum += p[1];
        wantSum += top.y * (gpu::diffuseAlbedo(glm::vec3(0.5f), 0.0f, f0, terms) + gpu::specularAlbedo(f0, terms)).y;
        ++floorPixels;
      }
    }
    ASSERT_GT(floorPixels, 5);
    double floor = floorSum / floorPixels, want = wantSum / floorPixels;
    EXPECT_GT(floor, 0.80 * want);
    EXPECT_LT(floor, 1.001 * want);
  }
}

// Cone-traced light through the BRDF's lobes (lib/shading.glsl composeIndirect): a floor of roughness 0.5 and base
// colour 0.5 under a uniform sky T, seen from 6 m (N.V 0.17) to 2 m (0.45) down the image's middle column.
// (1) The composed indirect light is the traced diffuse and specular light weighted by the lobes' directional albedo
// at the pixel's N.V (brdfAlbedoTerms at 64^2 directions here, not the table the GPU interpolates): within 1 %, the
// table's bilinear interpolation and the views' half floats. Schlick's F at N.V instead weighs it 15 % higher at
// N.V 0.18, 1.5 % at 0.4. (2) The reference tracer's floor, whose upper hemisphere is all sky, reflects T times that
// albedo (within 1.5 %: its noise over 16 columns). The cone tracer reads 9-11 % under it at every row, bounded here
// at 14 % below and 2 % above: the open floor's cones see its own voxels (docs/ACCURACY.md, "Known limits"). F at
// N.V read from 3.5 % over it at the far rows to 9 % under at the near ones, an error that follows the view angle.
TEST_F(LightingTest, ConeTracedLightIsReflectedByTheLobesDirectionalAlbedo) {
  const float roughness = 0.5f;
  const glm::vec3 sky(0.8f, 0.9f, 1.0f);
  Scene scene = environmentFloorScene(roughness);
  setEnvironment(scene, twoToneEnvironment(sky, sky));
  auto view = [&](const char* debugView) {
    Settings settings;
    settings.voxel.resolution = 32;
    applySetting(settings, std::string("render.debugView=") + debugView);
    Renderer renderer(scene, settings);
    renderer.render(sceneCamera(scene, 0, 1.0f), kSize, kSize);
    return renderer.readHdr();
  };
  ImageRGBA32F final = view("final"), indirect = view("indirect"), diffuse = view("indirect-diffuse"),
               specular = view("indirect-specular");
  PathTracer tracer(scene);
  ReferenceOptions o;
  o.width = o.height = kSize;
  o.samplesPerPixel = 256;
  o.jitter = false;
  ReferenceResult reference = tracer.render(sceneCamera(scene, 0, 1.0f), o);
  const int column = kSize / 2, band = 8;  // the reference's noise averaged over the columns column +- band
  int rows = 0;
  for (int row = 0; row < kSize; ++row) {
    // The pixel centre's ray (the camera's yfov 1.2, square image) and its N.V with the floor's normal +Y.
    double x = (2.0 * (column + 0.5) / kSize - 1.0) * std::tan(0.6),
           y = (1.0 - 2.0 * (row + 0.5) / kSize) * std::tan(0.6);
    double NdotV = -y / std::sqrt(x * x + y * y + 1.0);
    if (y >= 0.0 || -1.0 / y > 5.8 || -1.0 / y < 2.2) continue;  // the floor, 6 m to 2 m away, off its edges
    ++rows;
    SCOPED_TRACE(testing::Message() << "row " << row << ", N.V " << NdotV);
    size_t p = (static_cast<size_t>(row) * kSize + column) * 4;
    glm::vec3 terms = brdfAlbedoTerms(static_cast<float>(NdotV), roughness, 64);
    glm::vec3 f0(0.04f);
    glm::vec3 diffuseWeight = gpu::diffuseAlbedo(glm::vec3(0.5f), 0.0f, f0, terms);
    glm::vec3 specularWeight = gpu::specularAlbedo(f0, terms);
    double albedo = diffuseWeight.y + specularWeight.y;
    double composed = diffuseWeight.y * diffuse.pixels[p + 1] + specularWeight.y * specular.pixels[p + 1];
    EXPECT_NEAR(indirect.pixels[p + 1], composed, 0.01 * composed);
    double want = 0.0;
    for (int c = column - band; c < column + band; ++c)
      want += reference.image.pixels[(static_cast<size_t>(row) * kSize + c) * 4 + 1] / (2 * band);
    EXPECT_NEAR(want, albedo * sky.y, 0.015 * want);
    EXPECT_GT(final.pixels[p + 1], 0.86 * want);
    EXPECT_LT(final.pixels[p + 1], 1.02 * want);
  }
  EXPECT_GT(rows, 5);
}

}  // namespace
}  // namespace lucent
