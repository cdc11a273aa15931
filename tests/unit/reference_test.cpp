// The reference path tracer against independent answers: a furnace box (every bounce count has a closed form), a
// point, spot and directional light over a plane (noise-free at --bounces 0), an emissive square over a plane (the
// exact polygon irradiance; noisy, so checked against the tracer's own variance estimates), its sampling routines
// against uniform sampling, determinism (seeds, threads), and the `lucent reference` command.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "core/file.h"
#include "reference/path_tracer.h"
#include "reference/sampling.h"
#include "scene/environment.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"
#include "test_files.h"

namespace lucent {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Small scenes built in code: every list the loader fills, filled here.
struct TestScene {
  Scene scene;

  int material(const Material& m) {
    scene.materials.push_back(m);
    return static_cast<int>(scene.materials.size() - 1);
  }
  // A quad spanning center +- u +- v, facing cross(u, v).
  void quad(glm::vec3 center, glm::vec3 u, glm::vec3 v, int materialIndex) {
    glm::vec3 n = glm::normalize(glm::cross(u, v));
    glm::vec4 t(glm::normalize(u), 1.0f);
    Primitive p;
    p.firstVertex = static_cast<uint32_t>(scene.vertices.size());
    p.vertexCount = 4;
    p.firstIndex = static_cast<uint32_t>(scene.indices.size());
    p.indexCount = 6;
    p.material = materialIndex;
    for (glm::vec3 corner : {center - u - v, center + u - v, center + u + v, center - u + v}) {
      scene.vertices.push_back(Vertex{corner, n, t, {0, 0}});
      p.bounds.extend(corner);
    }
    scene.indices.insert(scene.indices.end(), {0, 1, 2, 0, 2, 3});
    Mesh mesh;
    mesh.primitives.push_back(p);
    scene.meshes.push_back(mesh);
    Node node;
    node.mesh = static_cast<int>(scene.meshes.size() - 1);
    addNode(node);
  }
  // An axis-aligned room from lo to hi, every face pointing inward.
  void room(glm::vec3 lo, glm::vec3 hi, int materialIndex) {
    glm::vec3 c = 0.5f * (lo + hi), h = 0.5f * (hi - lo);
    quad(c + glm::vec3(h.x, 0, 0), {0, 0, h.z}, {0, h.y, 0}, materialIndex);
    quad(c - glm::vec3(h.x, 0, 0), {0, h.y, 0}, {0, 0, h.z}, materialIndex);
    quad(c + glm::vec3(0, h.y, 0), {h.x, 0, 0}, {0, 0, h.z}, materialIndex);
    quad(c - glm::vec3(0, h.y, 0), {0, 0, h.z}, {h.x, 0, 0}, materialIndex);
    quad(c + glm::vec3(0, 0, h.z), {0, h.y, 0}, {h.x, 0, 0}, materialIndex);
    quad(c - glm::vec3(0, 0, h.z), {h.x, 0, 0}, {0, h.y, 0}, materialIndex);
  }
  void light(const Light& l, glm::vec3 position, glm::vec3 direction) {
    scene.lights.push_back(l);
    Node node;
    node.light = static_cast<int>(scene.lights.size() - 1);
    glm::vec3 up = std::abs(glm::normalize(direction).y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    node.world = glm::inverse(glm::lookAt(position, position + direction, up));  // local -Z along direction
    addNode(node);
  }
  void camera(const Camera& c, glm::vec3 position, glm::vec3 target, glm::vec3 up) {
    scene.cameras.push_back(c);
    Node node;
    node.camera = static_cast<int>(scene.cameras.size() - 1);
    node.world = glm::inverse(glm::lookAt(position, target, up));
    addNode(node);
  }
  void addNode(Node node) {
    node.local = node.world;
    int index = static_cast<int>(scene.nodes.size());
    scene.nodes.push_back(node);
    scene.roots.push_back(index);
    if (node.mesh >= 0) {
      scene.meshNodes.push_back(index);
      for (const Primitive& p : scene.meshes[static_cast<size_t>(node.mesh)].primitives)
        scene.bounds.extend(transformBounds(p.bounds, node.world));
    }
    if (node.light >= 0) scene.lightNodes.push_back(index);
    if (node.camera >= 0) scene.cameraNodes.push_back(index);
  }
};

Material diffuse(glm::vec3 albedo) {
  Material m;
  m.baseColorFactor = glm::vec4(albedo, 1.0f);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  return m;
}

// The primary ray through pixel (x, y)'s centre, as the tracer builds it (tests run with jitter off).
struct PixelRay {
  glm::dvec3 origin, direction;
};
PixelRay pixelRay(const CameraView& view, int x, int y, int width, int height) {
  glm::dmat4 cameraToWorld = glm::inverse(glm::dmat4(view.view));
  double ndcX = (x + 0.5) / width * 2.0 - 1.0, ndcY = 1.0 - (y + 0.5) / height * 2.0;
  double sx = view.projection[0][0], sy = view.projection[1][1];
  if (view.orthographic)
    return {glm::dvec3(cameraToWorld * glm::dvec4(ndcX / sx, ndcY / sy, 0.0, 1.0)),
            glm::normalize(glm::dvec3(cameraToWorld * glm::dvec4(0, 0, -1, 0)))};
  return {glm::dvec3(cameraToWorld[3]),
          glm::normalize(glm::dvec3(cameraToWorld * glm::dvec4(ndcX / sx, ndcY / sy, -1, 0)))};
}

glm::vec3 pixel(const ReferenceResult& r, int x, int y) {
  const float* p = &r.image.pixels[(static_cast<size_t>(y) * static_cast<size_t>(r.image.width) + x) * 4];
  return {p[0], p[1], p[2]};
}
glm::vec3 pixelVariance(const ReferenceResult& r, int x, int y) {
  const float* p = &r.variance[(static_cast<size_t>(y) * static_cast<size_t>(r.image.width) + x) * 3];
  return {p[0], p[1], p[2]};
}

// Mean of channel c over the image, and the standard error of that mean from the per-pixel variances.
std::pair<double, double> imageMean(const ReferenceResult& r, int c) {
  double sum = 0, variance = 0;
  size_t n = static_cast<size_t>(r.image.width) * static_cast<size_t>(r.image.height);
  for (size_t i = 0; i < n; ++i) {
    sum += r.image.pixels[i * 4 + static_cast<size_t>(c)];
    variance += r.variance[i * 3 + static_cast<size_t>(c)];
  }
  return {sum / static_cast<double>(n), std::sqrt(variance) / static_cast<double>(n)};
}

// ---------------------------------------------------------------------------------------------------------------
// (a) Furnace: a closed room of albedo a whose walls all emit Le. Every point sees Le plus a times what it receives,
// so unlimited bounces give Le / (1 - a) everywhere, and B bounces (direct light at vertices 0..B) give
// Le (1 + a + ... + a^(B+1)) = Le (1 - a^(B+2)) / (1 - a).

TestScene furnace(float albedo, float emission) {
  TestScene t;
  Material m = diffuse(glm::vec3(albedo));
  m.emissiveFactor = glm::vec3(1.0f);
  m.emissiveStrength = emission;
  t.room({-1, -1, -1}, {1, 1, 1}, t.material(m));
  Camera c;
  c.yfov = 1.4f;
  c.znear = 0.01f;
  t.camera(c, {0.1f, 0.2f, 0.3f}, {1.0f, -0.4f, -0.8f}, {0, 1, 0});  // looks into a corner: three walls
  return t;
}

TEST(ReferenceFurnace, ConvergesToLeOverOneMinusAlbedoForEveryBounceCount) {
  for (float albedo : {0.5f, 0.8f}) {
    const float emission = 0.75f;
    TestScene t = furnace(albedo, emission);
    PathTracer tracer(t.scene);
    CameraView view = sceneCamera(t.scene, 0, 1.0f);
    for (int bounces : {0, 1, 3, -1}) {
      SCOPED_TRACE(testing::Message() << "albedo " << albedo << ", bounces " << bounces);
      ReferenceOptions o;
      o.width = o.height = 16;
      o.samplesPerPixel = 64;
      o.bounces = bounces;
      o.seed = 7;
      o.lambertOnly = true;  // the glTF BRDF's albedo is not exactly a (Fresnel, GGX); Lambert's is
      ReferenceResult r = tracer.render(view, o);
      double a = albedo;
      double expected = bounces < 0 ? emission / (1.0 - a) : emission * (1.0 - std::pow(a, bounces + 2)) / (1.0 - a);
      auto [mean, standardError] = imageMean(r, 0);
      // 16x16 pixels x 64 samples: the standard error of the mean is ~0.1-0.5% of it. 4 standard errors (from the
      // tracer's per-pixel sample variances), plus 1e-5 relative for float accumulation.
      EXPECT_LT(standardError, 0.01 * expected);
      EXPECT_NEAR(mean, expected, 4.0 * standardError + 1e-5 * expected);
      EXPECT_EQ(r.discardedSamples, 0u);
      if (bounces == 0) {
        // Direct lighting alone has no random path length: every pixel is close to Le (1 + a).
        for (int y = 0; y < 16; ++y)
          for (int x = 0; x < 16; ++x) EXPECT_NEAR(pixel(r, x, y).x, expected, 0.1 * expected);
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// (b) Punctual lights over a plane at --bounces 0 with pixel-centre samples: next-event estimation of a delta light
// is deterministic and nothing else reaches the plane, so each pixel equals the analytic value to float precision.

struct PlaneView {
  TestScene t;
  CameraView view;
  static constexpr int size = 24;
};

// A 3 m x 3 m plane (y = 0, facing +y) seen straight down by an orthographic camera of half extent 1 m.
PlaneView planeScene(const Material& m) {
  PlaneView p;
  p.t.quad({0, 0, 0}, {1.5f, 0, 0}, {0, 0, -1.5f}, p.t.material(m));
  Camera c;
  c.perspective = false;
  c.xmag = c.ymag = 1.0f;
  c.znear = 0.01f;
  c.zfar = 10.0f;
  p.t.camera(c, {0, 2, 0}, {0, 0, 0}, {0, 0, -1});
  return p;
}

ReferenceResult renderDirect(const PlaneView& p, const PathTracer& tracer) {
  ReferenceOptions o;
  o.width = o.height = PlaneView::size;
  o.samplesPerPixel = 2;
  o.bounces = 0;
  o.jitter = false;
  o.lambertOnly = true;
  return tracer.render(p.view, o);
}

// Checks every pixel of `r` against radiance(point on the plane).
template <class F>
void expectPlanePixels(const PlaneView& p, const ReferenceResult& r, F radiance, double relative) {
  for (int y = 0; y < PlaneView::size; ++y) {
    for (int x = 0; x < PlaneView::size; ++x) {
      PixelRay ray = pixelRay(p.view, x, y, PlaneView::size, PlaneView::size);
      glm::dvec3 point = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
      glm::dvec3 expected = radiance(point);
      glm::vec3 got = pixel(r, x, y);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(got[c], expected[c], relative * std::max(expected[c], 1e-3)) << x << ", " << y << " channel " << c;
    }
  }
}

TEST(ReferenceDirect, PointLightOverADiffusePlaneIsAlbedoOverPiTimesICosOverDSquared) {
  const glm::dvec3 albedo(0.8, 0.5, 0.3), color(1.0, 0.9, 0.6), lightPosition(0.3, 0.7, -0.2);
  const double intensity = 5.0;  // candela
  PlaneView p = planeScene(diffuse(glm::vec3(albedo)));
  Light light;
  light.type = LightType::point;
  light.intensity = static_cast<float>(intensity);
  light.color = glm::vec3(color);
  p.t.light(light, glm::vec3(lightPosition), {0, -1, 0});
  p.view = sceneCamera(p.t.scene, 0, 1.0f);
  PathTracer tracer(p.t.scene);
  ReferenceResult r = renderDirect(p, tracer);
  // 1e-4 relative: float positions and the float BRDF against this double-precision formula.
  expectPlanePixels(
      p, r,
      [&](glm::dvec3 point) {
        glm::dvec3 toLight = lightPosition - point;
        double d2 = glm::dot(toLight, toLight), cosine = toLight.y / std::sqrt(d2);
        return albedo / kPi * color * (intensity * cosine / d2);
      },
      1e-4);
  EXPECT_EQ(r.discardedSamples, 0u);
}

TEST(ReferenceDirect, SpotConeAndRangeWindowFollowKhrLightsPunctual) {
  const glm::dvec3 albedo(0.7), lightPosition(0.1, 0.8, 0.2);
  PlaneView p = planeScene(diffuse(glm::vec3(albedo)));
  Light spot;
  spot.type = LightType::spot;
  spot.intensity = 4.0f;
  spot.innerConeAngle = 0.3f;
  spot.outerConeAngle = 0.6f;
  spot.range = 1.1f;  // cuts off inside the cone's footprint: the window shows too
  glm::dvec3 axis = glm::normalize(glm::dvec3(0.2, -1.0, 0.1));
  p.t.light(spot, glm::vec3(lightPosition), glm::vec3(axis));
  p.view = sceneCamera(p.t.scene, 0, 1.0f);
  PathTracer tracer(p.t.scene);
  ReferenceResult r = renderDirect(p, tracer);
  double cosOuter = std::cos(0.6), cosInner = std::cos(0.3);
  int lit = 0, dark = 0;
  expectPlanePixels(
      p, r,
      [&](glm::dvec3 point) {
        glm::dvec3 toLight = lightPosition - point;
        double d2 = glm::dot(toLight, toLight), d = std::sqrt(d2);
        double cd = glm::dot(axis, -toLight / d);
        double cone = std::clamp((cd - cosOuter) / (cosInner - cosOuter), 0.0, 1.0);
        double window = std::clamp(1.0 - std::pow(d / 1.1, 4.0), 0.0, 1.0);
        double e = 4.0 * cone * cone * window * window * (toLight.y / d) / d2;
        (e > 0 ? lit : dark)++;
        return albedo / kPi * e;
      },
      // The cone and window are steep: float error in the angle moves the value ~1e-6 / (cosInner - cosOuter).
      5e-4);
  EXPECT_GT(lit, 50);   // the test sees the cone,
  EXPECT_GT(dark, 50);  // and the cut-off around it
}

TEST(ReferenceDirect, DirectionalLightGivesLuxTimesCosine) {
  const glm::dvec3 albedo(0.6, 0.6, 0.9), travel = glm::normalize(glm::dvec3(0.4, -1.0, 0.3));
  PlaneView p = planeScene(diffuse(glm::vec3(albedo)));
  Light sun;
  sun.type = LightType::directional;
  sun.intensity = 3.0f;  // lux
  p.t.light(sun, {0, 5, 0}, glm::vec3(travel));
  p.view = sceneCamera(p.t.scene, 0, 1.0f);
  PathTracer tracer(p.t.scene);
  ReferenceResult r = renderDirect(p, tracer);
  expectPlanePixels(
      p, r, [&](glm::dvec3) { return albedo / kPi * (3.0 * -travel.y); }, 1e-5);
}

double luminanceOf(glm::vec3 c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

// Environment light sampling: a Lambertian plane under a map that is dark but for a small bright patch (the sun of an
// HDR sky, 4 x 2 texels of 64 x 32 at 2000) reads albedo / pi times the map's irradiance, which is integrated here over
// a 1024 x 512 grid of directions through environmentRadiance (the tracer's own lookup, bilinear), independently of the
// sampling. With the map sampled by its texels' power (each texel's the brightest of it and its neighbours, which
// the bilinear lookup reaches) the estimate's variance is 2.6 % of BSDF sampling's alone, and both agree with the
// integral within their noise.
TEST(ReferenceDirect, EnvironmentSamplingFindsASmallBrightSunAndStaysUnbiased) {
  const glm::dvec3 albedo(0.7, 0.7, 0.7);
  PlaneView p = planeScene(diffuse(glm::vec3(albedo)));
  Environment map;
  map.name = "sun patch";
  map.width = 64, map.height = 32;
  map.rgb.assign(64 * 32 * 3, 0.05f);
  for (int row = 8; row < 10; ++row)
    for (int column = 40; column < 44; ++column)
      for (int c = 0; c < 3; ++c) map.rgb[3 * (row * 64 + column) + c] = 2000.0f;
  p.t.scene.environment = map;
  p.view = sceneCamera(p.t.scene, 0, 1.0f);
  double irradiance = 0.0;  // over the upper hemisphere, cos theta d omega
  const int nu = 1024, nv = 512;
  for (int j = 0; j < nv / 2; ++j) {
    double theta = (j + 0.5) / nv * kPi;
    for (int i = 0; i < nu; ++i) {
      double phi = ((i + 0.5) / nu - 0.5) * 2.0 * kPi;
      glm::vec3 d(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
      double dOmega = (2.0 * kPi / nu) * (kPi / nv) * std::sin(theta);
      irradiance += luminanceOf(environmentRadiance(map, d)) * std::cos(theta) * dOmega;
    }
  }
  double expected = 0.7 / kPi * irradiance;
  PathTracer tracer(p.t.scene);
  auto render = [&](bool sampling) {
    ReferenceOptions o;
    o.width = o.height = PlaneView::size;
    o.samplesPerPixel = 16;
    o.bounces = 0;
    o.lambertOnly = true;
    o.environmentSampling = sampling;
    ReferenceResult r = tracer.render(p.view, o);
    double mean = 0.0, variance = 0.0;  // of the image's mean; per pixel variances of the pixel means
    size_t n = static_cast<size_t>(PlaneView::size) * PlaneView::size;
    for (size_t i = 0; i < n; ++i) {
      mean += luminanceOf(glm::vec3(r.image.pixels[4 * i], r.image.pixels[4 * i + 1], r.image.pixels[4 * i + 2]));
      variance += r.variance[3 * i + 1];
    }
    return std::make_pair(mean / static_cast<double>(n), variance / static_cast<double>(n));
  };
  auto [sampledMean, sampledVariance] = render(true);
  auto [bsdfMean, bsdfVariance] = render(false);
  std::printf("expected %.5f; sampled %.5f (pixel variance %.3g); BSDF only %.5f (%.3g)\n", expected, sampledMean,
              sampledVariance, bsdfMean, bsdfVariance);
  size_t n = static_cast<size_t>(PlaneView::size) * PlaneView::size;
  // The image mean's standard error: sqrt(mean pixel variance / pixels) (pixels independent), 4 of them allowed.
  EXPECT_NEAR(sampledMean, expected, 4.0 * std::sqrt(sampledVariance / static_cast<double>(n)) + 1e-3 * expected);
  EXPECT_NEAR(bsdfMean, expected, 4.0 * std::sqrt(bsdfVariance / static_cast<double>(n)) + 1e-3 * expected);
  EXPECT_LT(sampledVariance, 0.05 * bsdfVariance);  // measured 0.026 (27 against 1,060)
}

// The glTF BRDF (not Lambert) under a point light, against an independent double-precision formula.
double brdfCosine(glm::dvec3 n, glm::dvec3 v, glm::dvec3 l, double base, double metallic, double roughness) {
  double NdotL = glm::dot(n, l), NdotV = std::max(glm::dot(n, v), 1e-4);
  if (NdotL <= 0) return 0;
  glm::dvec3 h = glm::normalize(l + v);
  double NdotH = glm::dot(n, h), VdotH = glm::dot(v, h);
  double alpha = std::max(roughness * roughness, 2e-3), a2 = alpha * alpha;
  double dd = NdotH * NdotH * (a2 - 1) + 1, D = a2 / (kPi * dd * dd);
  double vis =
      0.5 / (NdotL * std::sqrt(NdotV * NdotV * (1 - a2) + a2) + NdotV * std::sqrt(NdotL * NdotL * (1 - a2) + a2));
  double f0 = 0.04 * (1 - metallic) + base * metallic, F = f0 + (1 - f0) * std::pow(1 - VdotH, 5.0);
  return ((1 - F) * (1 - metallic) * base / kPi + F * D * vis) * NdotL;
}

TEST(ReferenceDirect, GltfBrdfUnderAPointLightMatchesTheFormula) {
  for (double metallic : {0.0, 1.0}) {
    SCOPED_TRACE(metallic);
    Material m = diffuse(glm::vec3(0.9f));
    m.metallic = static_cast<float>(metallic);
    m.roughness = 0.4f;
    PlaneView p = planeScene(m);
    Light light;
    light.intensity = 2.0f;
    const glm::dvec3 lightPosition(0.2, 0.6, 0.1);
    p.t.light(light, glm::vec3(lightPosition), {0, -1, 0});
    p.view = sceneCamera(p.t.scene, 0, 1.0f);
    PathTracer tracer(p.t.scene);
    ReferenceOptions o;
    o.width = o.height = PlaneView::size;
    o.samplesPerPixel = 1;
    o.bounces = 0;
    o.jitter = false;
    ReferenceResult r = tracer.render(p.view, o);
    expectPlanePixels(
        p, r,
        [&](glm::dvec3 point) {
          glm::dvec3 toLight = lightPosition - point;
          double d2 = glm::dot(toLight, toLight);
          // Orthographic view straight down: V = +y everywhere.
          return glm::dvec3(brdfCosine({0, 1, 0}, {0, 1, 0}, toLight / std::sqrt(d2), 0.9, metallic, 0.4) * 2.0 / d2);
        },
        2e-4);
  }
}

// Alpha: a masked occluder casts a shadow only where alpha >= cutoff; a blended one lets 1 - alpha through on average.
TEST(ReferenceDirect, AlphaMaskCutsOutAndAlphaBlendTransmits) {
  const glm::dvec3 lightPosition(2.5, 1.0, 0.0);
  auto render = [&](AlphaMode mode, float alpha, int spp) {
    PlaneView p = planeScene(diffuse(glm::vec3(0.5f)));
    Material occluder = diffuse(glm::vec3(0.5f));
    occluder.alphaMode = mode;
    occluder.baseColorFactor.w = alpha;
    // At x 1.3..1.7, height 0.5: outside the view, its shadow falls on x 0.1..0.9.
    p.t.quad({1.5f, 0.5f, 0.0f}, {0.2f, 0, 0}, {0, 0, -3.0f}, p.t.material(occluder));
    Light light;
    light.intensity = 3.0f;
    p.t.light(light, glm::vec3(lightPosition), {0, -1, 0});
    p.view = sceneCamera(p.t.scene, 0, 1.0f);
    PathTracer tracer(p.t.scene);
    ReferenceOptions o;
    o.width = o.height = PlaneView::size;
    o.samplesPerPixel = spp;
    o.bounces = 0;
    o.jitter = false;
    o.lambertOnly = true;
    return std::make_pair(p, tracer.render(p.view, o));
  };
  auto unshadowed = [&](glm::dvec3 point) {
    glm::dvec3 toLight = lightPosition - point;
    double d2 = glm::dot(toLight, toLight);
    return glm::dvec3(0.5 / kPi * 3.0 * toLight.y / std::sqrt(d2) / d2);
  };
  auto inShadow = [](glm::dvec3 point) { return point.x > 0.12 && point.x < 0.88; };  // 0.1..0.9, off the edges
  {
    auto [p, r] = render(AlphaMode::mask, 0.3f, 1);  // below the cutoff: cut out, no shadow anywhere
    expectPlanePixels(p, r, unshadowed, 1e-4);
  }
  {
    auto [p, r] = render(AlphaMode::mask, 0.7f, 1);
    expectPlanePixels(
        p, r, [&](glm::dvec3 point) { return inShadow(point) ? glm::dvec3(0.0) : unshadowed(point); }, 1e-4);
  }
  {
    auto [p, r] = render(AlphaMode::blend, 0.3f, 64);
    double ratio = 0;
    int count = 0;
    for (int y = 0; y < PlaneView::size; ++y)
      for (int x = 0; x < PlaneView::size; ++x) {
        PixelRay ray = pixelRay(p.view, x, y, PlaneView::size, PlaneView::size);
        glm::dvec3 point = ray.origin + ray.direction * (-ray.origin.y / ray.direction.y);
        if (!inShadow(point)) continue;
        ratio += pixel(r, x, y).x / unshadowed(point).x;
        ++count;
      }
    ASSERT_GT(count, 100);
    // Each pixel averages 64 coin flips of probability 0.7 (sd 0.057); over >100 pixels the mean's sd is < 0.006.
    EXPECT_NEAR(ratio / count, 0.7, 0.025);
  }
}

// Base colour and emissive textures are sRGB (decoded before use); emission is factor x strength x texture.
TEST(ReferenceDirect, TexturesDecodeSrgbAndEmissiveStrengthScales) {
  Material m = diffuse(glm::vec3(1.0f, 0.5f, 1.0f));
  m.baseColor.image = 0;
  m.emissive.image = 1;
  m.emissiveFactor = glm::vec3(0.5f, 1.0f, 1.0f);
  m.emissiveStrength = 4.0f;
  PlaneView p = planeScene(m);
  p.t.scene.images.push_back(Image{"base", 1, 1, {128, 64, 255, 255}});
  p.t.scene.images.push_back(Image{"emissive", 1, 1, {200, 10, 0, 255}});
  Light light;
  light.intensity = 2.0f;
  const glm::dvec3 lightPosition(0.0, 0.8, 0.0);
  p.t.light(light, glm::vec3(lightPosition), {0, -1, 0});
  p.view = sceneCamera(p.t.scene, 0, 1.0f);
  PathTracer tracer(p.t.scene);
  ReferenceResult r = renderDirect(p, tracer);
  auto decode = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  glm::dvec3 albedo(decode(128 / 255.0), 0.5 * decode(64 / 255.0), 1.0);
  glm::dvec3 emission = glm::dvec3(0.5, 1.0, 1.0) * 4.0 * glm::dvec3(decode(200 / 255.0), decode(10 / 255.0), 0.0);
  expectPlanePixels(
      p, r,
      [&](glm::dvec3 point) {
        glm::dvec3 toLight = lightPosition - point;
        double d2 = glm::dot(toLight, toLight);
        return emission + albedo / kPi * (2.0 * toLight.y / std::sqrt(d2) / d2);
      },
      1e-4);
}

// Numerics: a 1e30 cd light stays finite and exact; infinite emission is discarded sample by sample and counted.
TEST(ReferenceDirect, HugeIntensitiesStayFiniteAndNonFiniteSamplesAreCounted) {
  {
    PlaneView p = planeScene(diffuse(glm::vec3(0.5f)));
    Light light;
    light.intensity = 1e30f;
    p.t.light(light, {0.0f, 1.0f, 0.0f}, {0, -1, 0});
    p.view = sceneCamera(p.t.scene, 0, 1.0f);
    PathTracer tracer(p.t.scene);
    ReferenceResult r = renderDirect(p, tracer);
    EXPECT_EQ(r.discardedSamples, 0u);
    expectPlanePixels(
        p, r,
        [&](glm::dvec3 point) {
          glm::dvec3 toLight = glm::dvec3(0, 1, 0) - point;
          double d2 = glm::dot(toLight, toLight);
          return glm::dvec3(0.5 / kPi * 1e30 * toLight.y / std::sqrt(d2) / d2);
        },
        1e-4);
  }
  {
    Material glowing = diffuse(glm::vec3(0.5f));
    glowing.emissiveFactor = glm::vec3(1.0f);
    glowing.emissiveStrength = std::numeric_limits<float>::infinity();
    PlaneView p = planeScene(glowing);
    p.view = sceneCamera(p.t.scene, 0, 1.0f);
    PathTracer tracer(p.t.scene);
    EXPECT_EQ(tracer.emissiveTriangleCount(), 0u);  // an infinite power cannot be sampled by power
    ReferenceResult r = renderDirect(p, tracer);
    EXPECT_EQ(r.discardedSamples, r.samples);
    for (float v : r.image.pixels) EXPECT_TRUE(std::isfinite(v));
  }
}

// ---------------------------------------------------------------------------------------------------------------
// (d) An emissive square over a plane. The irradiance from a polygon of uniform radiance L at a point is exact
// (Lambert's contour formula): E = L/2 sum_i angle(v_i, v_i+1) (n . unit(v_i x v_i+1)), v_i the corners seen from
// the point.

double polygonIrradiance(const std::vector<glm::dvec3>& corners, glm::dvec3 point, glm::dvec3 normal, double L) {
  double sum = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    glm::dvec3 a = glm::normalize(corners[i] - point), b = glm::normalize(corners[(i + 1) % corners.size()] - point);
    glm::dvec3 c = glm::cross(a, b);
    double length = glm::length(c);
    if (length < 1e-15) continue;
    sum += std::atan2(length, glm::dot(a, b)) * glm::dot(normal, c / length);
  }
  return 0.5 * L * std::abs(sum);
}

TEST(ReferenceArea, PolygonIrradianceOracleAgreesWithTheDiskFormula) {
  // The test's own oracle: a 512-gon of radius r at height h, seen from below its centre: E = pi L r^2 / (h^2 + r^2).
  double r = 0.4, h = 0.7, L = 3.0;
  std::vector<glm::dvec3> corners;
  for (int i = 0; i < 512; ++i)
    corners.push_back({r * std::cos(2 * kPi * i / 512), h, r * std::sin(2 * kPi * i / 512)});
  double disk = kPi * L * r * r / (h * h + r * r);
  EXPECT_NEAR(polygonIrradiance(corners, {0, 0, 0}, {0, 1, 0}, L), disk, 1e-4 * disk);  // polygon vs circle area
}

struct AreaScene {
  TestScene t;
  CameraView view;
  std::vector<glm::dvec3> corners;  // the emitter
  double height = 0.6, half = 0.3, radiance = 2.5;
  static constexpr int size = 20;
};

// A square emitter (facing down, black so it reflects nothing) over a grey plane, seen from the side and below the
// emitter, so the image holds the emitter's face, the lit plane and the background.
AreaScene areaScene(const Material& floor) {
  AreaScene s;
  s.t.quad({0, 0, 0}, {2, 0, 0}, {0, 0, -2}, s.t.material(floor));
  Material light = diffuse(glm::vec3(0.0f));
  light.emissiveFactor = glm::vec3(1.0f);
  light.emissiveStrength = static_cast<float>(s.radiance);
  float h = static_cast<float>(s.height), a = static_cast<float>(s.half);
  s.t.quad({0, h, 0}, {a, 0, 0}, {0, 0, a}, s.t.material(light));  // cross((a,0,0), (0,0,a)) points down
  s.corners = {{-s.half, s.height, -s.half},
               {s.half, s.height, -s.half},
               {s.half, s.height, s.half},
               {-s.half, s.height, s.half}};
  Camera c;
  c.yfov = 1.1f;
  c.znear = 0.01f;
  s.t.camera(c, {0.0f, 0.35f, 1.1f}, {0.0f, 0.15f, 0.0f}, {0, 1, 0});
  s.view = sceneCamera(s.t.scene, 0, 1.0f);
  return s;
}

// What pixel (x, y)'s centre ray sees: 0 background, 1 emitter, 2 plane; `point` gets the plane point. -1: the ray
// passes within 1e-3 of the emitter's edge, where float and double may disagree.
int classify(const AreaScene& s, int x, int y, glm::dvec3& point) {
  PixelRay ray = pixelRay(s.view, x, y, AreaScene::size, AreaScene::size);
  double tEmitter = (s.height - ray.origin.y) / ray.direction.y;
  if (tEmitter > 0) {
    glm::dvec3 q = ray.origin + tEmitter * ray.direction;
    double margin = std::max(std::abs(q.x), std::abs(q.z)) - s.half;
    if (std::abs(margin) < 1e-3) return -1;
    if (margin < 0) return 1;
  }
  double tPlane = -ray.origin.y / ray.direction.y;
  if (tPlane <= 0) return 0;
  point = ray.origin + tPlane * ray.direction;
  return std::max(std::abs(point.x), std::abs(point.z)) < 2.0 ? 2 : 0;
}

TEST(ReferenceArea, EmissiveSquareOverADiffusePlaneMatchesTheExactIrradiance) {
  const double albedo = 0.75;
  AreaScene s = areaScene(diffuse(glm::vec3(static_cast<float>(albedo))));
  PathTracer tracer(s.t.scene);
  EXPECT_EQ(tracer.emissiveTriangleCount(), 2u);
  ReferenceOptions o;
  o.width = o.height = AreaScene::size;
  o.samplesPerPixel = 64;
  o.bounces = 0;
  o.jitter = false;  // pixel centres: the expected value of each pixel is exact
  o.lambertOnly = true;
  o.seed = 3;
  ReferenceResult r = tracer.render(s.view, o);
  double sumError = 0, sumVariance = 0, sumExpected = 0;
  int counts[3] = {0, 0, 0};
  for (int y = 0; y < AreaScene::size; ++y) {
    for (int x = 0; x < AreaScene::size; ++x) {
      glm::dvec3 point;
      int what = classify(s, x, y, point);
      if (what < 0) continue;
      ++counts[what];
      double got = pixel(r, x, y).x;
      if (what == 0) {
        EXPECT_EQ(got, 0.0);
      } else if (what == 1) {
        EXPECT_NEAR(got, s.radiance, 1e-5 * s.radiance);  // emission seen directly: no sampling
      }
      if (what != 2) continue;
      double expected = albedo / kPi * polygonIrradiance(s.corners, point, {0, 1, 0}, s.radiance);
      double variance = pixelVariance(r, x, y).x;
      // Per pixel: 64 samples of a bounded estimator; 5 of its own standard errors, plus 1e-4 relative.
      EXPECT_NEAR(got, expected, 5.0 * std::sqrt(variance) + 1e-4 * expected) << x << ", " << y;
      sumError += got - expected;
      sumVariance += variance;
      sumExpected += expected;
    }
  }
  EXPECT_GT(counts[0], 0);
  EXPECT_GT(counts[1], 10);
  EXPECT_GT(counts[2], 100);
  // Over every plane pixel: the summed error is within 4 standard errors of the sum, which is < 0.5% of the sum.
  EXPECT_LT(std::sqrt(sumVariance), 0.005 * sumExpected);
  EXPECT_NEAR(sumError, 0.0, 4.0 * std::sqrt(sumVariance));
}

TEST(ReferenceArea, GlossyPlaneUnderTheSquareMatchesQuadrature) {
  // The glTF BRDF (rough metal: most of the light comes through the GGX lobe, where BSDF sampling and light sampling
  // both matter) against a 300x300 midpoint quadrature of the emitter, for a few pixels.
  Material metal = diffuse(glm::vec3(0.9f));
  metal.metallic = 1.0f;
  metal.roughness = 0.35f;
  AreaScene s = areaScene(metal);
  PathTracer tracer(s.t.scene);
  ReferenceOptions o;
  o.width = o.height = AreaScene::size;
  o.samplesPerPixel = 256;
  o.bounces = 0;
  o.jitter = false;
  o.seed = 11;
  ReferenceResult r = tracer.render(s.view, o);
  glm::dvec3 eye(s.view.position);
  double sumError = 0, sumVariance = 0, sumExpected = 0;
  for (int y = 10; y < AreaScene::size; y += 2) {
    for (int x = 1; x < AreaScene::size; x += 3) {
      glm::dvec3 point;
      if (classify(s, x, y, point) != 2) continue;
      glm::dvec3 v = glm::normalize(eye - point);
      const int n = 300;
      double e = 0, cell = (2 * s.half / n) * (2 * s.half / n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          glm::dvec3 q(-s.half + (i + 0.5) * 2 * s.half / n, s.height, -s.half + (j + 0.5) * 2 * s.half / n);
          glm::dvec3 d = q - point;
          double d2 = glm::dot(d, d);
          glm::dvec3 l = d / std::sqrt(d2);
          e += brdfCosine({0, 1, 0}, v, l, 0.9, 1.0, 0.35) * s.radiance * l.y / d2 * cell;  // cos at the light = l.y
        }
      }
      double got = pixel(r, x, y).x, variance = pixelVariance(r, x, y).x;
      EXPECT_NEAR(got, e, 5.0 * std::sqrt(variance) + 2e-3 * e) << x << ", " << y;  // 2e-3: quadrature error
      sumError += got - e, sumVariance += variance, sumExpected += e;
    }
  }
  EXPECT_GT(sumExpected, 0.0);
  EXPECT_LT(std::sqrt(sumVariance), 0.02 * sumExpected);
  EXPECT_NEAR(sumError, 0.0, 4.0 * std::sqrt(sumVariance) + 2e-3 * sumExpected);
}

// ---------------------------------------------------------------------------------------------------------------
// Sampling: GGX visible-normal samples, weighted by 1 / pdfGgxReflection, integrate a function to the same value as
// uniform hemisphere samples do (a wrong pdf would bias every glossy reflection of the tracer).

TEST(ReferenceSampling, GgxVisibleNormalPdfMatchesItsSamples) {
  for (float alpha : {0.25f, 0.6f, 1.0f}) {
    for (float viewAngle : {0.0f, 0.7f, 1.3f}) {
      SCOPED_TRACE(testing::Message() << "alpha " << alpha << ", view angle " << viewAngle);
      glm::vec3 V(std::sin(viewAngle), 0.0f, std::cos(viewAngle)), N(0, 0, 1);
      float roughness = std::sqrt(alpha);
      auto g = [&](glm::vec3 L) {
        return gpu::evaluateBrdfCosine(N, V, L, glm::vec3(1.0f), 1.0f, roughness).x;  // pure GGX specular
      };
      const int n = 100000;
      reference::Rng rng(1, 2, 3);
      double importance = 0, importanceSq = 0, uniform = 0, uniformSq = 0;
      for (int i = 0; i < n; ++i) {
        glm::vec3 H = reference::sampleGgxVisibleNormal(V, alpha, rng.uniform2());
        glm::vec3 L = 2.0f * glm::dot(V, H) * H - V;
        double w = 0;
        if (L.z > 0) {
          glm::vec3 Hn = glm::normalize(V + L);
          w = g(L) / reference::pdfGgxReflection(V.z, Hn.z, alpha);
        }
        importance += w, importanceSq += w * w;
        glm::vec2 u = rng.uniform2();
        float z = u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * reference::kPi * u.y;
        double wu = g({r * std::cos(phi), r * std::sin(phi), z}) * 2.0 * kPi;
        uniform += wu, uniformSq += wu * wu;
      }
      importance /= n, uniform /= n;
      double varI = (importanceSq / n - importance * importance) / n, varU = (uniformSq / n - uniform * uniform) / n;
      EXPECT_NEAR(importance, uniform, 4.0 * std::sqrt(varI + varU));
      EXPECT_LT(std::sqrt(varI), 0.02 * importance);  // and importance sampling is what makes it cheap
    }
  }
}

// ---------------------------------------------------------------------------------------------------------------
// (c) Determinism: two seeds agree within their noise; one seed gives the same bits with 1 and 2 threads.

TEST(ReferenceDeterminism, SeedsAgreeWithinNoiseAndThreadsDoNotChangeABit) {
  Scene scene = loadDefaultScene();
  PathTracer tracer(scene);
  CameraView view = sceneCamera(scene, -1, 1.0f);
  ReferenceOptions o;
  o.width = o.height = 24;
  o.samplesPerPixel = 16;
  o.seed = 1;
  o.threads = 1;
  ReferenceResult a1 = tracer.render(view, o);
  o.threads = 2;
  ReferenceResult a2 = tracer.render(view, o);
  ASSERT_EQ(a1.image.pixels.size(), a2.image.pixels.size());
  EXPECT_EQ(std::memcmp(a1.image.pixels.data(), a2.image.pixels.data(), a1.image.pixels.size() * sizeof(float)), 0);
  EXPECT_EQ(a1.rays, a2.rays);
  o.seed = 2;
  ReferenceResult b = tracer.render(view, o);
  EXPECT_NE(std::memcmp(a1.image.pixels.data(), b.image.pixels.data(), a1.image.pixels.size() * sizeof(float)), 0);
  for (int c = 0; c < 3; ++c) {
    // Mean difference over the pixels against its standard error (the two images' variances add).
    double difference = 0, variance = 0;
    size_t n = static_cast<size_t>(o.width * o.height);
    for (size_t i = 0; i < n; ++i) {
      difference += a1.image.pixels[i * 4 + c] - b.image.pixels[i * 4 + c];
      variance += a1.variance[i * 3 + c] + b.variance[i * 3 + c];
    }
    EXPECT_GT(variance, 0.0);
    double pixels = static_cast<double>(n);
    EXPECT_NEAR(difference / pixels, 0.0, 4.0 * std::sqrt(variance) / pixels) << "channel " << c;
  }
}

// ---------------------------------------------------------------------------------------------------------------
// (e) The command line.

std::pair<int, std::string> runLucent(const std::string& arguments, const std::filesystem::path& dir) {
  std::filesystem::path errors = dir / "stderr.txt";
  std::string command =
      std::string(LUCENT_COMMAND) + " " + arguments + " >" + (dir / "stdout.txt").string() + " 2>" + errors.string();
  int status = std::system(command.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(errors)};
}

TEST(ReferenceCli, RendersTheCornellBoxToAnExr) {
  auto dir = test::scratchDir("reference_cli");
  auto [status, err] = runLucent("reference --width 16 --height 16 --spp 1 -o " + (dir / "ref.exr").string(), dir);
  ASSERT_EQ(status, 0) << err;
  ImageRGBA32F image = readExr(dir / "ref.exr");
  ASSERT_EQ(image.width, 16);
  ASSERT_EQ(image.height, 16);
  double sum = 0;
  for (float v : image.pixels) {
    ASSERT_TRUE(std::isfinite(v));
    sum += v;
  }
  EXPECT_GT(sum, 16 * 16);  // alpha alone is 256; the box is lit
  std::string out = readFile(dir / "stdout.txt");
  EXPECT_NE(out.find("wrote " + (dir / "ref.exr").string()), std::string::npos) << out;
  EXPECT_NE(out.find("discarded 0 NaN/Inf"), std::string::npos) << out;
}

TEST(ReferenceCli, SameSeedSameFileWithAnyThreadCount) {
  // Each run builds its own BVH: the bits must not depend on the build or on the threads either.
  auto dir = test::scratchDir("reference_cli_threads");
  for (int threads : {1, 2}) {
    auto [status, err] =
        runLucent("reference --width 16 --height 12 --spp 2 --seed 5 --bounces 2 --threads " + std::to_string(threads) +
                      " -o " + (dir / (std::to_string(threads) + ".exr")).string(),
                  dir);
    ASSERT_EQ(status, 0) << err;
  }
  ImageRGBA32F one = readExr(dir / "1.exr"), two = readExr(dir / "2.exr");
  ASSERT_EQ(one.pixels.size(), two.pixels.size());
  EXPECT_EQ(std::memcmp(one.pixels.data(), two.pixels.data(), one.pixels.size() * sizeof(float)), 0);
}

TEST(ReferenceCli, MissingSceneIsOneLineAndBadOptionsAreUsageErrors) {
  auto dir = test::scratchDir("reference_cli_errors");
  auto [status, err] = runLucent("reference /nonexistent/scene.gltf -o " + (dir / "x.exr").string(), dir);
  EXPECT_EQ(status, 1);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("/nonexistent/scene.gltf: file not found"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "x.exr"));
  EXPECT_EQ(runLucent("reference --spp 0", dir).first, 2);
  EXPECT_EQ(runLucent("reference --bounces -2", dir).first, 2);
  EXPECT_EQ(runLucent("reference -o out.png", dir).first, 2);
  EXPECT_EQ(runLucent("reference --bogus", dir).first, 2);
  auto [helpStatus, helpErr] = runLucent("reference --help", dir);
  EXPECT_EQ(helpStatus, 0);
  EXPECT_NE(readFile(dir / "stdout.txt").find("--bounces B"), std::string::npos);
}

}  // namespace
}  // namespace lucent
