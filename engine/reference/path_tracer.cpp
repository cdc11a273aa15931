#include "reference/path_tracer.h"

#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <thread>

#include "core/error.h"
#include "glsl/shared/brdf.h"
#include "glsl/shared/environment.h"
#include "glsl/shared/lights.h"
#include "reference/sampling.h"
#include "render/gpu_light.h"
#include "scene/environment.h"
#include "scene/image_io.h"

namespace lucent {

using reference::Frame;
using reference::kPi;
using reference::luminance;
using reference::maxComponent;
using reference::Rng;

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr int kMaxVertices = 1024;      // unlimited bounces: Russian roulette ends paths long before this
constexpr int kRouletteFromVertex = 3;  // Russian roulette after 3 bounces
constexpr int kTileSize = 16;

struct WorldVertex {
  glm::vec3 position, normal;
  glm::vec4 tangent;
  glm::vec4 texcoord{0.0f};  // xy TEXCOORD_0, zw TEXCOORD_1
  glm::vec4 color{1.0f};     // COLOR_0, which multiplies the base colour
};

struct Triangle {
  std::array<uint32_t, 3> vertices;  // into Impl::vertices, in the order that makes the winding normal the front
  const Material* material;
};

float reduceCoordinate(float x, int n, Wrap wrap) {
  if (!std::isfinite(x)) return 0.0f;
  float size = static_cast<float>(n);
  if (wrap == Wrap::clampToEdge) return std::clamp(x, -1.0f, size + 1.0f);
  float period = wrap == Wrap::mirroredRepeat ? 2.0f * size : size;
  return x - period * std::floor(x / period);
}

// A surface point where a ray landed, with its material evaluated.
struct Surface {
  glm::vec3 position;
  glm::vec3 geometricNormal;  // unit, on the side the ray came from
  glm::vec3 shadingNormal;    // interpolated and normal-mapped, flipped with the geometric normal on back faces
  glm::vec3 baseColor;
  float metallic = 0, roughness = 1;
  glm::vec3 emission;  // radiance emitted back along the ray (0 from the back of a single-sided material)
  uint32_t triangle = 0;
};

// The BSDF at a surface for one outgoing direction V: the shared glTF BRDF, sampled by a lobe mixture.
struct Bsdf {
  glm::vec3 N, Ng, V;
  glm::vec3 baseColor;
  float metallic, roughness, alpha;
  float specularProbability;  // chance of sampling the GGX lobe instead of the cosine lobe
  bool lambertOnly;

  Bsdf(const Surface& s, const glm::vec3& v, bool lambert)
      : N(s.shadingNormal),
        Ng(s.geometricNormal),
        V(v),
        baseColor(s.baseColor),
        metallic(s.metallic),
        roughness(s.roughness),
        alpha(gpu::alphaFromRoughness(s.roughness)),
        lambertOnly(lambert) {
    float NdotV = glm::dot(N, V);
    if (lambertOnly || NdotV <= 0.0f) {
      // A shading normal facing away from the viewer (normal maps, interpolated normals at silhouettes): visible
      // normals are undefined there, and the cosine lobe alone still covers every direction the BRDF reflects into.
      specularProbability = 0.0f;
      return;
    }
    // Lobe weights: the Fresnel reflectance at the viewing angle against the diffuse albedo it leaves.
    float specular = luminance(gpu::fresnelSchlick(gpu::specularF0(baseColor, metallic), NdotV));
    float diffuse = (1.0f - metallic) * luminance(baseColor) * (1.0f - specular);
    specularProbability = specular + diffuse > 0.0f ? specular / (specular + diffuse) : 0.5f;
    if (diffuse > 0.0f) specularProbability = std::clamp(specularProbability, 0.1f, 0.9f);
  }

  // f(V, L) cos(theta_L); 0 for directions below the geometric surface (they would leave through the surface).
  glm::vec3 evaluate(const glm::vec3& L) const {
    if (glm::dot(Ng, L) <= 0.0f) return glm::vec3(0.0f);
    if (lambertOnly) return baseColor * (std::max(glm::dot(N, L), 0.0f) / kPi);
    return gpu::evaluateBrdfCosine(N, V, L, baseColor, metallic, roughness);
  }

  // Solid-angle density with which sample() returns L.
  float pdf(const glm::vec3& L) const {
    float NdotL = glm::dot(N, L);
    if (NdotL <= 0.0f || glm::dot(Ng, L) <= 0.0f) return 0.0f;
    float p = (1.0f - specularProbability) * NdotL / kPi;
    if (specularProbability > 0.0f) {
      glm::vec3 H = glm::normalize(V + L);
      p += specularProbability * reference::pdfGgxReflection(glm::dot(N, V), glm::dot(N, H), alpha);
    }
    return p;
  }

  // Draws L; returns false when the sample carries nothing (below the surface).
  bool sample(Rng& rng, glm::vec3& L, glm::vec3& weight, float& density) const {
    float choice = rng.uniform();
    glm::vec2 u = rng.uniform2();
    Frame frame(N);
    if (choice < specularProbability) {
      glm::vec3 H = frame.toWorld(reference::sampleGgxVisibleNormal(frame.toLocal(V), alpha, u));
      L = 2.0f * glm::dot(V, H) * H - V;
    } else {
      L = frame.toWorld(reference::sampleCosineHemisphere(u));
    }
    float length = glm::length(L);
    if (!(length > 0.0f)) return false;
    L /= length;
    density = pdf(L);
    if (!(density > 0.0f)) return false;
    weight = evaluate(L) / density;
    return maxComponent(weight) > 0.0f;
  }
};

struct Hit {
  bool found = false;
  float t = 0, u = 0, v = 0;
  uint32_t triangle = 0;
};

}  // namespace

struct PathTracer::Impl {
  const Scene& scene;
  Material defaultMaterial;  // the glTF default, for primitives without a valid material index
  RTCDevice device = nullptr;
  RTCScene rtcScene = nullptr;
  std::vector<WorldVertex> vertices;
  std::vector<Triangle> triangles;
  std::array<std::vector<uint32_t>, 2> geometryTriangles;  // Embree primID -> triangle; geometry 0 opaque, 1 masked
                                                           // or blended (through alphaFilter)
  std::vector<gpu::GpuLight> lights;
  // Emissive triangles, sampled by power: area times the luminance of emissiveFactor * emissiveStrength.
  std::vector<uint32_t> emitters;
  std::vector<double> emitterCdf;        // cumulative selection probability, emitters.size() entries, last = 1
  std::vector<float> emitterPdfPerArea;  // per triangle: selection probability / area (0: not an emitter)
  float epsilon = 1e-5f;                 // scene-size part of ray offsets, metres
  // The environment map's texels for light sampling (empty without a map): the cumulative probability of each row
  // (height entries) and within each row of each texel (width x height), by luminance x sin(theta), the texel's
  // share of the sphere.
  std::vector<double> environmentRowCdf, environmentTexelCdf;
  std::vector<float> environmentTexelProbability;  // per texel

  Impl(const Scene& s, int threads);
  ~Impl() {
    if (rtcScene) rtcReleaseScene(rtcScene);
    if (device) rtcReleaseDevice(device);
  }

  const Material& materialOf(int index) const {
    return index >= 0 && static_cast<size_t>(index) < scene.materials.size()
               ? scene.materials[static_cast<size_t>(index)]
               : defaultMaterial;
  }

  // Bilinear (or nearest, by the sampler's magnification filter) lookup without mipmaps: the tracer's pixel samples
  // integrate the texture over each pixel's footprint themselves. sRGB textures decode before filtering, as on the GPU.
  // `meshUv`: both texcoord sets (xy TEXCOORD_0, zw TEXCOORD_1), of which the reference reads its own.
  glm::vec4 sampleTexture(const TextureRef& ref, glm::vec4 meshUv, bool srgb) const {
    if (!ref.valid() || static_cast<size_t>(ref.image) >= scene.images.size()) return glm::vec4(1.0f);
    glm::vec2 uv = ref.transformUv(ref.texCoord == 1 ? glm::vec2(meshUv.z, meshUv.w) : glm::vec2(meshUv));
    const Image& image = scene.images[static_cast<size_t>(ref.image)];
    if (image.width <= 0 || image.height <= 0 ||
        image.rgba.size() < static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4)
      return glm::vec4(1.0f);
    SamplerDesc sampler = ref.sampler >= 0 && static_cast<size_t>(ref.sampler) < scene.samplers.size()
                              ? scene.samplers[static_cast<size_t>(ref.sampler)]
                              : SamplerDesc{};
    const std::array<float, 256>& decode = srgbByteToLinear();
    auto texel = [&](int x, int y) {
      const uint8_t* p =
          &image.rgba[(static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4];
      if (srgb) return glm::vec4(decode[p[0]], decode[p[1]], decode[p[2]], p[3] / 255.0f);
      return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
    };
    float x = reduceCoordinate(uv.x * static_cast<float>(image.width), image.width, sampler.wrapS);
    float y = reduceCoordinate(uv.y * static_cast<float>(image.height), image.height, sampler.wrapT);
    if (sampler.magFilter == Filter::nearest) {
      return texel(wrapTexel(static_cast<int>(std::floor(x)), image.width, sampler.wrapS),
                   wrapTexel(static_cast<int>(std::floor(y)), image.height, sampler.wrapT));
    }
    x -= 0.5f, y -= 0.5f;
    float x0 = std::floor(x), y0 = std::floor(y);
    float fx = x - x0, fy = y - y0;
    int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
    int xa = wrapTexel(ix, image.width, sampler.wrapS), xb = wrapTexel(ix + 1, image.width, sampler.wrapS);
    int ya = wrapTexel(iy, image.height, sampler.wrapT), yb = wrapTexel(iy + 1, image.height, sampler.wrapT);
    return glm::mix(glm::mix(texel(xa, ya), texel(xb, ya), fx), glm::mix(texel(xa, yb), texel(xb, yb), fx), fy);
  }

  glm::vec4 texcoordAt(const Triangle& tri, float u, float v) const {
    const WorldVertex& a = vertices[tri.vertices[0]];
    const WorldVertex& b = vertices[tri.vertices[1]];
    const WorldVertex& c = vertices[tri.vertices[2]];
    return (1.0f - u - v) * a.texcoord + u * b.texcoord + v * c.texcoord;
  }

  glm::vec4 colorAt(const Triangle& tri, float u, float v) const {
    const WorldVertex& a = vertices[tri.vertices[0]];
    const WorldVertex& b = vertices[tri.vertices[1]];
    const WorldVertex& c = vertices[tri.vertices[2]];
    return (1.0f - u - v) * a.color + u * b.color + v * c.color;
  }

  // Whether a ray stops at barycentric (u, v): alpha-masked materials cut out where alpha < cutoff; blended ones
  // stop a ray with probability alpha (stochastic transparency, `random` uniform in [0, 1)), which on average
  // composites them over what lies behind as alpha blending does.
  bool opaqueAt(const Triangle& tri, float u, float v, float random) const {
    const Material& m = *tri.material;
    if (m.alphaMode == AlphaMode::opaque) return true;
    float alpha =
        colorAt(tri, u, v).w * m.baseColorFactor.w * sampleTexture(m.baseColor, texcoordAt(tri, u, v), true).w;
    return m.alphaMode == AlphaMode::mask ? alpha >= m.alphaCutoff : random < alpha;
  }

  glm::vec3 emissionAt(const Triangle& tri, float u, float v) const {
    const Material& m = *tri.material;
    glm::vec3 e = m.emissiveFactor * m.emissiveStrength;
    if (m.emissive.valid()) e *= glm::vec3(sampleTexture(m.emissive, texcoordAt(tri, u, v), true));
    return e;
  }

  glm::vec3 windingNormal(const Triangle& tri) const {
    const glm::vec3& a = vertices[tri.vertices[0]].position;
    return glm::cross(vertices[tri.vertices[1]].position - a, vertices[tri.vertices[2]].position - a);
  }

  // Offsets a point off its surface, to the side `direction` leaves through.
  glm::vec3 offset(const glm::vec3& p, const glm::vec3& normal, const glm::vec3& direction) const {
    float size = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    float distance = epsilon + size * 1e-6f;  // ~8 float ulps of the position
    return p + (glm::dot(direction, normal) >= 0.0f ? normal : -normal) * distance;
  }

  // Embree's context, extended (Embree 3 passes it through to filters): `salt` is the tracing sample's random number
  // for the stochastic transparency of blended materials.
  struct TraceContext {
    RTCIntersectContext embree;
    uint32_t salt;
  };

  Hit intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, uint32_t salt) const {
    TraceContext context;
    rtcInitIntersectContext(&context.embree);
    context.salt = salt;
    RTCRayHit rh;
    rh.ray.org_x = origin.x, rh.ray.org_y = origin.y, rh.ray.org_z = origin.z;
    rh.ray.dir_x = direction.x, rh.ray.dir_y = direction.y, rh.ray.dir_z = direction.z;
    rh.ray.tnear = tnear, rh.ray.tfar = tfar;
    rh.ray.time = 0.0f, rh.ray.mask = 0xffffffffu, rh.ray.id = 0, rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID, rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(rtcScene, &context.embree, &rh);
    Hit hit;
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
    hit.found = true;
    hit.t = rh.ray.tfar, hit.u = rh.hit.u, hit.v = rh.hit.v;
    hit.triangle = geometryTriangles[rh.hit.geomID][rh.hit.primID];
    return hit;
  }

  bool occluded(const glm::vec3& origin, const glm::vec3& direction, float tfar, uint32_t salt) const {
    TraceContext context;
    rtcInitIntersectContext(&context.embree);
    context.salt = salt;
    RTCRay ray;
    ray.org_x = origin.x, ray.org_y = origin.y, ray.org_z = origin.z;
    ray.dir_x = direction.x, ray.dir_y = direction.y, ray.dir_z = direction.z;
    ray.tnear = 0.0f, ray.tfar = tfar;
    ray.time = 0.0f, ray.mask = 0xffffffffu, ray.id = 0, ray.flags = 0;
    rtcOccluded1(rtcScene, &context.embree, &ray);
    return ray.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
  }

  // The surface a ray travelling along `direction` found, as gbuffer.frag reconstructs it (plus emission).
  Surface surfaceAt(const Hit& hit, const glm::vec3& direction) const {
    const Triangle& tri = triangles[hit.triangle];
    const Material& m = *tri.material;
    const WorldVertex& a = vertices[tri.vertices[0]];
    const WorldVertex& b = vertices[tri.vertices[1]];
    const WorldVertex& c = vertices[tri.vertices[2]];
    float w = 1.0f - hit.u - hit.v;
    Surface s;
    // Barycentric position, not origin + t * direction: it lies on the triangle to float precision however far away
    // the ray started.
    s.position = w * a.position + hit.u * b.position + hit.v * c.position;
    glm::vec3 ng = glm::normalize(windingNormal(tri));
    bool front = glm::dot(ng, direction) < 0.0f;
    glm::vec4 uv = w * a.texcoord + hit.u * b.texcoord + hit.v * c.texcoord;

    glm::vec3 N = w * a.normal + hit.u * b.normal + hit.v * c.normal;
    float nLength = glm::length(N);
    N = nLength > 0.0f ? N / nLength : ng;
    if (m.normal.valid()) {
      glm::vec4 tangent = w * a.tangent + hit.u * b.tangent + hit.v * c.tangent;
      glm::vec3 T = glm::vec3(tangent) - N * glm::dot(N, glm::vec3(tangent));
      float tangentLength = glm::length(T);
      T = tangentLength > 1e-8f ? T / tangentLength : glm::vec3(0.0f);
      glm::vec3 B = glm::cross(N, T) * tangent.w;
      glm::vec3 tn = glm::vec3(sampleTexture(m.normal, uv, false)) * 2.0f - 1.0f;
      tn.x *= m.normalScale, tn.y *= m.normalScale;
      glm::vec3 mapped = T * tn.x + B * tn.y + N * tn.z;
      if (glm::dot(mapped, mapped) > 1e-12f) N = glm::normalize(mapped);
    }
    s.geometricNormal = front ? ng : -ng;
    s.shadingNormal = front ? N : -N;

    glm::vec4 base = colorAt(tri, hit.u, hit.v) * m.baseColorFactor * sampleTexture(m.baseColor, uv, true);
    s.baseColor = glm::vec3(base);
    glm::vec4 mr = sampleTexture(m.metallicRoughness, uv, false);  // glTF: roughness in G, metallic in B
    s.roughness = std::clamp(m.roughness * mr.y, 0.0f, 1.0f);
    s.metallic = std::clamp(m.metallic * mr.z, 0.0f, 1.0f);
    s.emission = (front || m.doubleSided) && m.emits() ? emissionAt(tri, hit.u, hit.v) : glm::vec3(0.0f);
    s.triangle = hit.triangle;
    return s;
  }

  // Solid-angle density with which emitter sampling picks the point `hit` found from `distance` away.
  float emitterPdf(const Surface& s, float distance, const glm::vec3& direction) const {
    float perArea = emitterPdfPerArea[s.triangle];
    if (perArea <= 0.0f) return 0.0f;
    float cosine = std::abs(glm::dot(s.geometricNormal, direction));
    return cosine > 0.0f ? perArea * distance * distance / cosine : 0.0f;
  }

  // Next-event estimation at `s`: every punctual light, one direction of the environment map and one emissive
  // triangle, the last two weighted against BSDF sampling.
  glm::vec3 directLight(const Surface& s, const Bsdf& bsdf, Rng& rng, uint64_t& rays,
                        const ReferenceOptions& options) const {
    glm::vec3 sum(0.0f);
    if (samplesEnvironment(options)) {
      glm::vec3 L = sampleEnvironment(rng);
      glm::vec3 f = bsdf.evaluate(L);
      if (maxComponent(f) > 0.0f) {
        ++rays;
        if (!occluded(offset(s.position, s.geometricNormal, L), L, kInfinity, rng.next())) {
          float pdf = environmentPdf(L);
          sum += f * outside(L, options) * (reference::powerHeuristic(pdf, bsdf.pdf(L)) / pdf);
        }
      }
    }
    for (const gpu::GpuLight& light : lights) {
      gpu::LightSample ls = gpu::sampleLight(light, s.position);
      if (!(maxComponent(ls.irradiance) > 0.0f)) continue;
      glm::vec3 f = bsdf.evaluate(ls.L);
      if (!(maxComponent(f) > 0.0f)) continue;
      glm::vec3 origin = offset(s.position, s.geometricNormal, ls.L);
      float tfar = ls.distance > 0.0f ? ls.distance * (1.0f - 1e-5f) : kInfinity;
      ++rays;
      if (!occluded(origin, ls.L, tfar, rng.next())) sum += f * ls.irradiance;
    }
    if (emitters.empty()) return sum;
    float pick = rng.uniform();
    glm::vec2 u = rng.uniform2();
    size_t index =
        static_cast<size_t>(std::upper_bound(emitterCdf.begin(), emitterCdf.end(), pick) - emitterCdf.begin());
    index = std::min(index, emitters.size() - 1);
    const Triangle& tri = triangles[emitters[index]];
    glm::vec2 bary = reference::sampleTriangle(u);
    const glm::vec3& a = vertices[tri.vertices[0]].position;
    glm::vec3 q =
        a + bary.x * (vertices[tri.vertices[1]].position - a) + bary.y * (vertices[tri.vertices[2]].position - a);
    glm::vec3 toLight = q - s.position;
    float distanceSquared = glm::dot(toLight, toLight);
    if (!(distanceSquared > 0.0f)) return sum;
    float distance = std::sqrt(distanceSquared);
    glm::vec3 L = toLight / distance;
    glm::vec3 nq = glm::normalize(windingNormal(tri));
    float cosLight = -glm::dot(nq, L);  // > 0: the light's front faces the surface
    if (!(cosLight > 0.0f) && !tri.material->doubleSided) return sum;
    cosLight = std::abs(cosLight);
    if (!(cosLight > 0.0f)) return sum;
    glm::vec3 f = bsdf.evaluate(L);
    float coverage = rng.uniform();
    if (!(maxComponent(f) > 0.0f) || !opaqueAt(tri, bary.x, bary.y, coverage)) return sum;
    glm::vec3 emitted = emissionAt(tri, bary.x, bary.y);
    if (!(maxComponent(emitted) > 0.0f)) return sum;
    float pdfLight = emitterPdfPerArea[emitters[index]] * distanceSquared / cosLight;
    // The shadow ray aims from the offset origin at q: along L itself, the offset would bring the ray to the light's
    // plane before q by epsilon / cos(theta), past the margin below at grazing angles.
    glm::vec3 origin = offset(s.position, s.geometricNormal, L);
    glm::vec3 shadowRay = q - origin;
    float shadowLength = glm::length(shadowRay);
    glm::vec3 shadowDirection = shadowRay / shadowLength;
    float tfar = shadowLength * (1.0f - 1e-5f) - epsilon;  // stop short of the emitter itself
    if (!(tfar > 0.0f)) return sum;
    ++rays;
    if (occluded(origin, shadowDirection, tfar, rng.next())) return sum;
    float weight = reference::powerHeuristic(pdfLight, bsdf.pdf(L));
    return sum + f * emitted * (weight / pdfLight);
  }

  // Embree filter of the alpha-tested geometry (ID 1): rejects hits where the material lets the ray through. The
  // random number of blended materials hashes the sample's salt, the ray and the triangle: deterministic, and
  // independent between the layers one ray crosses.
  static void alphaFilter(const RTCFilterFunctionNArguments* args) {
    const Impl& impl = *static_cast<const Impl*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] == 0) continue;
      uint32_t prim = RTCHitN_primID(args->hit, args->N, i);
      const Triangle& tri = impl.triangles[impl.geometryTriangles[1][prim]];
      float random = 0.0f;
      if (tri.material->alphaMode == AlphaMode::blend) {
        auto bits = [&](float x) { return static_cast<uint64_t>(std::bit_cast<uint32_t>(x)); };
        RTCRayN* ray = args->ray;
        unsigned n = args->N;
        uint64_t salt = reinterpret_cast<const TraceContext*>(args->context)->salt;
        uint64_t key = reference::hash64(salt) ^
                       reference::hash64(bits(RTCRayN_org_x(ray, n, i)) | (bits(RTCRayN_org_y(ray, n, i)) << 32)) ^
                       reference::hash64(bits(RTCRayN_org_z(ray, n, i)) | (bits(RTCRayN_dir_x(ray, n, i)) << 32)) ^
                       reference::hash64(bits(RTCRayN_dir_y(ray, n, i)) | (bits(RTCRayN_dir_z(ray, n, i)) << 32)) ^
                       prim;
        random = static_cast<float>(reference::hash64(key) >> 40) * 0x1p-24f;
      }
      if (!impl.opaqueAt(tri, RTCHitN_u(args->hit, args->N, i), RTCHitN_v(args->hit, args->N, i), random))
        args->valid[i] = 0;
    }
  }

  // Environment light sampling: with probability kEnvironmentTexels a texel by its power, uniformly in (u, v) within
  // it, else a direction uniform on the sphere, so that every direction the bilinear lookup gives light has density.
  static constexpr float kEnvironmentTexels = 0.9f;
  glm::vec3 sampleEnvironment(Rng& rng) const {
    if (rng.uniform() >= kEnvironmentTexels) {
      glm::vec2 u = rng.uniform2();
      float z = 1.0f - 2.0f * u.x, r = std::sqrt(std::max(0.0f, 1.0f - z * z)), phi = 2.0f * kPi * u.y;
      return glm::vec3(r * std::cos(phi), z, r * std::sin(phi));
    }
    const Environment& e = scene.environment;
    double pickRow = rng.uniform(), pickTexel = rng.uniform();
    size_t row =
        std::min(static_cast<size_t>(std::upper_bound(environmentRowCdf.begin(), environmentRowCdf.end(), pickRow) -
                                     environmentRowCdf.begin()),
                 static_cast<size_t>(e.height - 1));
    auto first = environmentTexelCdf.begin() + static_cast<std::ptrdiff_t>(row * static_cast<size_t>(e.width));
    size_t column = std::min(static_cast<size_t>(std::upper_bound(first, first + e.width, pickTexel) - first),
                             static_cast<size_t>(e.width - 1));
    glm::vec2 u = rng.uniform2();
    float phi = ((static_cast<float>(column) + u.x) / static_cast<float>(e.width) - 0.5f) * 2.0f * kPi;
    float theta = (static_cast<float>(row) + u.y) / static_cast<float>(e.height) * kPi;
    return glm::vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
  }
  // Its density over solid angle in direction `d`.
  float environmentPdf(glm::vec3 d) const {
    const Environment& e = scene.environment;
    glm::vec2 uv = gpu::environmentUv(d);
    int column = std::clamp(static_cast<int>(uv.x * static_cast<float>(e.width)), 0, e.width - 1);
    int row = std::clamp(static_cast<int>(uv.y * static_cast<float>(e.height)), 0, e.height - 1);
    float sinTheta = std::sqrt(std::max(0.0f, 1.0f - d.y * d.y));
    float texel = environmentTexelProbability[static_cast<size_t>(row) * static_cast<size_t>(e.width) +
                                              static_cast<size_t>(column)];
    float perSolidAngle = sinTheta > 1e-7f ? texel * static_cast<float>(e.width) * static_cast<float>(e.height) /
                                                 (2.0f * kPi * kPi * sinTheta)
                                           : 0.0f;
    return kEnvironmentTexels * perSolidAngle + (1.0f - kEnvironmentTexels) / (4.0f * kPi);
  }
  bool samplesEnvironment(const ReferenceOptions& options) const {
    return options.environmentSampling && !environmentRowCdf.empty();
  }

  // What a ray that leaves the scene along `direction` sees: the environment map, else render.background.
  glm::vec3 outside(glm::vec3 direction, const ReferenceOptions& options) const {
    return scene.environment.present() ? environmentRadiance(scene.environment, direction) : options.background;
  }

  // One path's radiance estimate along a camera ray.
  glm::vec3 radiance(glm::vec3 origin, glm::vec3 direction, float tnear, float tfar, const ReferenceOptions& options,
                     Rng& rng, uint64_t& rays) const {
    ++rays;
    Hit hit = intersect(origin, direction, tnear, tfar, rng.next());
    if (!hit.found) return outside(direction, options);
    Surface s = surfaceAt(hit, direction);
    glm::vec3 L = s.emission;
    glm::vec3 throughput(1.0f);
    int lastVertex = options.bounces < 0 ? kMaxVertices - 1 : std::min(options.bounces, kMaxVertices - 1);
    for (int vertex = 0;; ++vertex) {
      Bsdf bsdf(s, -direction, options.lambertOnly);
      L += throughput * directLight(s, bsdf, rng, rays, options);
      glm::vec3 weight;
      float bsdfPdf = 0.0f;
      if (!bsdf.sample(rng, direction, weight, bsdfPdf)) break;
      throughput *= weight;
      if (vertex >= kRouletteFromVertex) {
        float survive = std::min(maxComponent(throughput), 0.95f);
        if (!(rng.uniform() < survive)) break;
        throughput /= survive;
      }
      origin = offset(s.position, s.geometricNormal, direction);
      ++rays;
      hit = intersect(origin, direction, 0.0f, kInfinity, rng.next());
      if (!hit.found) {
        // The environment map shares what it gives with its light sampling; a constant background is BSDF
        // sampling's alone.
        float share =
            samplesEnvironment(options) ? reference::powerHeuristic(bsdfPdf, environmentPdf(direction)) : 1.0f;
        L += throughput * outside(direction, options) * share;
        break;
      }
      Surface next = surfaceAt(hit, direction);
      if (maxComponent(next.emission) > 0.0f) {
        float pdfLight = emitterPdf(next, hit.t, direction);
        L += throughput * next.emission * (pdfLight > 0.0f ? reference::powerHeuristic(bsdfPdf, pdfLight) : 1.0f);
      }
      if (vertex >= lastVertex) break;
      s = next;
    }
    return L;
  }
};

namespace {

void embreeError(void*, RTCError code, const char* message) {
  // Reported through rtcGetDeviceError after each build step; logging here would interleave with the progress bar.
  (void)code, (void)message;
}

}  // namespace

PathTracer::Impl::Impl(const Scene& s, int threads) : scene(s) {
  // World-space triangles of every primitive of every mesh node, as GpuScene draws them.
  for (int nodeIndex : scene.meshNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(nodeIndex)];
    if (node.mesh < 0 || static_cast<size_t>(node.mesh) >= scene.meshes.size()) continue;
    glm::mat3 linear(node.world);
    glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
    bool mirrored = glm::determinant(linear) < 0.0f;  // glTF: a negative determinant reverses the winding
    for (const Primitive& primitive : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      if (static_cast<size_t>(primitive.firstVertex) + primitive.vertexCount > scene.vertices.size() ||
          static_cast<size_t>(primitive.firstIndex) + primitive.indexCount > scene.indices.size())
        fail("{}: a primitive of mesh {} lies outside the scene's vertex or index arrays", scene.source, node.mesh);
      if (!scene.colors.empty() && scene.colors.size() != scene.vertices.size())
        fail("{}: {} vertex colours for {} vertices", scene.source, scene.colors.size(), scene.vertices.size());
      if (!scene.texcoords1.empty() && scene.texcoords1.size() != scene.vertices.size())
        fail("{}: {} TEXCOORD_1 for {} vertices", scene.source, scene.texcoords1.size(), scene.vertices.size());
      uint32_t base = static_cast<uint32_t>(vertices.size());
      for (uint32_t i = 0; i < primitive.vertexCount; ++i) {
        const Vertex& v = scene.vertices[primitive.firstVertex + i];
        WorldVertex out;
        out.position = glm::vec3(node.world * glm::vec4(v.position, 1.0f));
        out.normal = normalMatrix * v.normal;
        out.tangent = glm::vec4(linear * glm::vec3(v.tangent), v.tangent.w);
        out.texcoord = glm::vec4(
            v.texcoord, scene.texcoords1.empty() ? glm::vec2(0.0f) : scene.texcoords1[primitive.firstVertex + i]);
        if (!scene.colors.empty()) {
          // Decoded as the GPU's normalized RGBA8 attribute is: byte / 255.
          uint32_t packed = scene.colors[primitive.firstVertex + i];
          for (int c = 0; c < 4; ++c) out.color[c] = static_cast<float>((packed >> (8 * c)) & 0xffu) / 255.0f;
        }
        vertices.push_back(out);
      }
      const Material* material = &materialOf(primitive.material);
      for (uint32_t i = 0; i + 2 < primitive.indexCount; i += 3) {
        std::array<uint32_t, 3> idx;
        for (uint32_t k = 0; k < 3; ++k) {
          uint32_t local = scene.indices[primitive.firstIndex + i + k];
          if (local >= primitive.vertexCount)
            fail("{}: a triangle index is out of its primitive's range", scene.source);
          idx[k] = base + local;
        }
        if (mirrored) std::swap(idx[1], idx[2]);
        // Degenerate triangles have no area to hit or emit from.
        const glm::vec3& p0 = vertices[idx[0]].position;
        if (!(glm::length(glm::cross(vertices[idx[1]].position - p0, vertices[idx[2]].position - p0)) > 0.0f)) continue;
        triangles.push_back(Triangle{idx, material});
      }
    }
  }

  for (int nodeIndex : scene.lightNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(nodeIndex)];
    if (node.light >= 0 && static_cast<size_t>(node.light) < scene.lights.size())
      lights.push_back(encodeLight(scene.lights[static_cast<size_t>(node.light)], node.world));
  }

  // Emitters by power.
  emitterPdfPerArea.assign(triangles.size(), 0.0f);
  std::vector<double> power;
  for (uint32_t t = 0; t < triangles.size(); ++t) {
    const Material& m = *triangles[t].material;
    if (!m.emits()) continue;
    double area = 0.5 * glm::length(windingNormal(triangles[t]));
    double p = area * luminance(m.emissiveFactor * m.emissiveStrength);
    if (!(p > 0.0) || !std::isfinite(p)) continue;
    emitters.push_back(t);
    power.push_back(p);
  }
  double total = 0.0;
  for (double p : power) total += p;
  double running = 0.0;
  for (size_t i = 0; i < emitters.size(); ++i) {
    running += power[i];
    emitterCdf.push_back(running / total);
    double area = 0.5 * glm::length(windingNormal(triangles[emitters[i]]));
    emitterPdfPerArea[emitters[i]] = static_cast<float>(power[i] / total / area);
  }
  if (!emitterCdf.empty()) emitterCdf.back() = 1.0;

  if (const Environment& e = scene.environment; e.present()) {
    size_t w = static_cast<size_t>(e.width), h = static_cast<size_t>(e.height);
    std::vector<double> texelPower(w * h);
    double mapTotal = 0.0;
    for (size_t row = 0; row < h; ++row) {
      double sinTheta = std::sin((static_cast<double>(row) + 0.5) / static_cast<double>(h) * kPi);
      for (size_t column = 0; column < w; ++column) {
        // The brightest of the texel and its neighbours: the bilinear lookup brings a neighbour's light into it.
        double brightest = 0.0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            size_t y = static_cast<size_t>(std::clamp(static_cast<int>(row) + dy, 0, static_cast<int>(h) - 1));
            size_t x = (column + w + static_cast<size_t>(dx + 1) - 1) % w;  // around in longitude
            const float* rgb = &e.rgb[3 * (y * w + x)];
            brightest = std::max(brightest, static_cast<double>(luminance(glm::vec3(rgb[0], rgb[1], rgb[2]))));
          }
        texelPower[row * w + column] = brightest * sinTheta;
        mapTotal += texelPower[row * w + column];
      }
    }
    if (mapTotal > 0.0 && std::isfinite(mapTotal)) {
      environmentRowCdf.resize(h);
      environmentTexelCdf.resize(w * h);
      environmentTexelProbability.resize(w * h);
      double rows = 0.0;
      for (size_t row = 0; row < h; ++row) {
        double rowPower = 0.0;
        for (size_t column = 0; column < w; ++column) rowPower += texelPower[row * w + column];
        double inRow = 0.0;
        for (size_t column = 0; column < w; ++column) {
          inRow += texelPower[row * w + column];
          environmentTexelCdf[row * w + column] = rowPower > 0.0 ? inRow / rowPower : 1.0;
          environmentTexelProbability[row * w + column] = static_cast<float>(texelPower[row * w + column] / mapTotal);
        }
        environmentTexelCdf[row * w + w - 1] = 1.0;
        rows += rowPower;
        environmentRowCdf[row] = rows / mapTotal;
      }
      environmentRowCdf.back() = 1.0;
    }
  }

  Bounds bounds;
  for (const WorldVertex& v : vertices) bounds.extend(v.position);
  if (!bounds.empty()) epsilon = std::max(1e-5f * glm::length(bounds.extent()), 1e-9f);

  std::string config = threads > 0 ? "threads=" + std::to_string(threads) : std::string();
  device = rtcNewDevice(config.empty() ? nullptr : config.c_str());
  if (!device) fail("Embree: cannot create a device (error {})", static_cast<int>(rtcGetDeviceError(nullptr)));
  rtcSetDeviceErrorFunction(device, embreeError, nullptr);
  rtcScene = rtcNewScene(device);
  rtcSetSceneFlags(rtcScene, RTC_SCENE_FLAG_ROBUST);  // no leaks through shared edges: a closed box stays closed
  rtcSetSceneBuildQuality(rtcScene, RTC_BUILD_QUALITY_HIGH);
  for (uint32_t t = 0; t < triangles.size(); ++t)
    geometryTriangles[triangles[t].material->alphaMode == AlphaMode::opaque ? 0 : 1].push_back(t);
  for (unsigned g = 0; g < 2; ++g) {
    const std::vector<uint32_t>& list = geometryTriangles[g];
    if (list.empty()) continue;
    RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Embree reads vertex buffers with 16-byte loads: one float of padding past the last vertex.
    auto* positions = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size() + 1));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                   3 * sizeof(uint32_t), list.size()));
    if (!positions || !indices) fail("Embree: out of memory for {} triangles", list.size());
    for (size_t v = 0; v < vertices.size(); ++v)
      for (int k = 0; k < 3; ++k) positions[3 * v + static_cast<size_t>(k)] = vertices[v].position[k];
    for (int k = 0; k < 3; ++k) positions[3 * vertices.size() + static_cast<size_t>(k)] = 0.0f;
    for (size_t i = 0; i < list.size(); ++i)
      for (size_t k = 0; k < 3; ++k) indices[3 * i + k] = triangles[list[i]].vertices[k];
    if (g == 1) {
      rtcSetGeometryUserData(geometry, this);
      rtcSetGeometryIntersectFilterFunction(geometry, alphaFilter);
      rtcSetGeometryOccludedFilterFunction(geometry, alphaFilter);
    }
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(rtcScene, geometry, g);  // the ID indexes geometryTriangles
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(rtcScene);
  if (RTCError error = rtcGetDeviceError(device); error != RTC_ERROR_NONE)
    fail("{}: Embree failed to build the ray-tracing structure (error {})", scene.source, static_cast<int>(error));
}

PathTracer::PathTracer(const Scene& scene, int threads) : impl_(std::make_unique<Impl>(scene, threads)) {}
PathTracer::~PathTracer() = default;

size_t PathTracer::triangleCount() const { return impl_->triangles.size(); }
size_t PathTracer::emissiveTriangleCount() const { return impl_->emitters.size(); }
float PathTracer::rayOffset() const { return impl_->epsilon; }

ReferenceResult PathTracer::render(const CameraView& view, const ReferenceOptions& options) const {
  if (options.width <= 0 || options.height <= 0)
    fail("reference image size {}x{} is empty", options.width, options.height);
  if (options.samplesPerPixel <= 0) fail("reference: {} samples per pixel", options.samplesPerPixel);
  auto start = std::chrono::steady_clock::now();
  const Impl& impl = *impl_;
  const int width = options.width, height = options.height;

  // Camera rays from the view matrix and the projection's scale terms (the projection itself maps to reversed depth;
  // only its x/y scales and near/far planes matter here).
  glm::mat4 cameraToWorld = glm::inverse(view.view);
  glm::mat3 rotation(cameraToWorld);
  const glm::mat4& P = view.projection;
  float scaleX = P[0][0], scaleY = P[1][1];
  float znear = 0.0f, zfar = kInfinity;
  if (view.orthographic) {
    if (P[2][2] != 0.0f) znear = (P[3][2] - 1.0f) / P[2][2], zfar = P[3][2] / P[2][2];
  } else {
    znear = P[3][2] / (P[2][2] + 1.0f);
    if (P[2][2] > 0.0f) zfar = P[3][2] / P[2][2];
  }

  ReferenceResult result;
  result.image.width = width, result.image.height = height;
  result.image.pixels.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0.0f);
  result.variance.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 3, 0.0f);

  int tilesX = (width + kTileSize - 1) / kTileSize, tilesY = (height + kTileSize - 1) / kTileSize;
  int tileCount = tilesX * tilesY;
  std::atomic<int> nextTile{0}, tilesDone{0};
  std::atomic<uint64_t> rays{0}, discarded{0};
  std::mutex mutex;
  std::condition_variable finished;

  auto renderTile = [&](int tile, uint64_t& tileRays, uint64_t& tileDiscarded) {
    int x0 = (tile % tilesX) * kTileSize, y0 = (tile / tilesX) * kTileSize;
    for (int y = y0; y < std::min(y0 + kTileSize, height); ++y) {
      for (int x = x0; x < std::min(x0 + kTileSize, width); ++x) {
        size_t pixel = static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x);
        glm::dvec3 sum(0.0), sumSquares(0.0);
        int kept = 0;
        for (int sample = 0; sample < options.samplesPerPixel; ++sample) {
          Rng rng(options.seed, pixel, static_cast<uint64_t>(sample));
          glm::vec2 jitter = rng.uniform2();
          if (!options.jitter) jitter = glm::vec2(0.5f);
          float ndcX = (static_cast<float>(x) + jitter.x) / static_cast<float>(width) * 2.0f - 1.0f;
          float ndcY = 1.0f - (static_cast<float>(y) + jitter.y) / static_cast<float>(height) * 2.0f;
          glm::vec3 origin, direction;
          float tnear, tfar;
          if (view.orthographic) {
            origin = glm::vec3(cameraToWorld * glm::vec4(ndcX / scaleX, ndcY / scaleY, 0.0f, 1.0f));
            direction = glm::normalize(rotation * glm::vec3(0.0f, 0.0f, -1.0f));
            tnear = znear, tfar = zfar;
          } else {
            origin = glm::vec3(cameraToWorld[3]);
            glm::vec3 d = rotation * glm::vec3(ndcX / scaleX, ndcY / scaleY, -1.0f);
            float length = glm::length(d);
            direction = d / length;
            tnear = znear * length, tfar = zfar * length;  // the planes z = -near, -far in view space
          }
          glm::vec3 value = impl.radiance(origin, direction, tnear, tfar, options, rng, tileRays);
          if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z)) {
            ++tileDiscarded;
            continue;
          }
          glm::dvec3 v(value);
          sum += v;
          sumSquares += v * v;
          ++kept;
        }
        if (kept > 0) {
          glm::dvec3 mean = sum / static_cast<double>(kept);
          for (int c = 0; c < 3; ++c)
            result.image.pixels[pixel * 4 + static_cast<size_t>(c)] = static_cast<float>(mean[c]);
          if (kept > 1) {
            glm::dvec3 sampleVariance =
                glm::max(sumSquares - static_cast<double>(kept) * mean * mean, glm::dvec3(0.0)) / (kept - 1.0);
            for (int c = 0; c < 3; ++c)
              result.variance[pixel * 3 + static_cast<size_t>(c)] = static_cast<float>(sampleVariance[c] / kept);
          }
        }
        result.image.pixels[pixel * 4 + 3] = 1.0f;
      }
    }
  };

  int threadCount = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
  threadCount = std::clamp(threadCount, 1, std::max(tileCount, 1));
  std::vector<std::thread> workers;
  for (int t = 0; t < threadCount; ++t) {
    workers.emplace_back([&] {
      uint64_t localRays = 0, localDiscarded = 0;
      for (int tile = nextTile++; tile < tileCount; tile = nextTile++) {
        renderTile(tile, localRays, localDiscarded);
        if (++tilesDone == tileCount) {
          std::lock_guard<std::mutex> lock(mutex);
          finished.notify_all();
        }
      }
      rays += localRays;
      discarded += localDiscarded;
    });
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (tilesDone.load() < tileCount) {
      finished.wait_for(lock, std::chrono::milliseconds(100));
      if (options.progress && tilesDone.load() < tileCount) {
        lock.unlock();
        options.progress(tilesDone.load(), tileCount);
        lock.lock();
      }
    }
  }
  for (std::thread& worker : workers) worker.join();
  if (options.progress) options.progress(tileCount, tileCount);

  result.samples =
      static_cast<uint64_t>(width) * static_cast<uint64_t>(height) * static_cast<uint64_t>(options.samplesPerPixel);
  result.discardedSamples = discarded.load();
  result.rays = rays.load();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lucent
