// Random numbers and the sampling routines of the reference path tracer: a counter-based seed per (seed, pixel,
// sample) so images do not depend on how pixels are spread over threads, cosine-weighted hemisphere sampling,
// GGX sampling of visible normals (Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 2018), uniform
// triangle sampling, and the power heuristic (Veach 1997).
#pragma once

#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

#include "glsl/shared/brdf.h"

namespace lucent::reference {

inline constexpr float kPi = gpu::PI;

// SplitMix64 finalizer (Steele et al. 2014): a bijective 64-bit hash with full avalanche.
inline uint64_t hash64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// PCG32 (O'Neill 2014, XSH-RR output), seeded from a hash of (seed, pixel, sample): each sample's stream depends only
// on those three numbers.
class Rng {
 public:
  Rng(uint64_t seed, uint64_t pixel, uint64_t sample) {
    uint64_t key = hash64(hash64(seed) ^ hash64(pixel * 0x100000001b3ull + sample));
    increment_ = (hash64(key) << 1) | 1u;
    state_ = 0;
    next();
    state_ += key;
    next();
  }
  uint32_t next() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + increment_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rotation = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rotation) | (xorshifted << ((32u - rotation) & 31u));
  }
  // Uniform in [0, 1): 24 random bits, so 1 is never returned.
  float uniform() { return static_cast<float>(next() >> 8) * 0x1p-24f; }
  glm::vec2 uniform2() {
    float a = uniform();
    return {a, uniform()};
  }

 private:
  uint64_t state_ = 0, increment_ = 1;
};

inline float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }
inline float maxComponent(const glm::vec3& c) { return std::max(c.x, std::max(c.y, c.z)); }

// An orthonormal basis around unit n (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
struct Frame {
  glm::vec3 t, b, n;
  explicit Frame(const glm::vec3& normal) : n(normal) {
    float sign = std::copysign(1.0f, n.z);
    float a = -1.0f / (sign + n.z);
    float c = n.x * n.y * a;
    t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
    b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
  }
  glm::vec3 toLocal(const glm::vec3& v) const { return {glm::dot(v, t), glm::dot(v, b), glm::dot(v, n)}; }
  glm::vec3 toWorld(const glm::vec3& v) const { return v.x * t + v.y * b + v.z * n; }
};

// Cosine-weighted direction in the local frame (z up); pdf = cos(theta) / pi.
inline glm::vec3 sampleCosineHemisphere(glm::vec2 u) {
  float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1.0f - u.x))};
}

// Smith's masking G1(V) for GGX, with the same alpha as the BRDF's distributionGgx.
inline float smithG1Ggx(float NdotV, float alpha) {
  float a2 = alpha * alpha;
  return 2.0f * NdotV / (NdotV + std::sqrt(a2 + (1.0f - a2) * NdotV * NdotV));
}

// A GGX microfacet normal visible from `V` (local frame, V.z > 0), distributed as D_V(H) = G1(V) max(0, V.H) D(H)
// / V.z (Heitz 2018, listing 1, isotropic alpha).
inline glm::vec3 sampleGgxVisibleNormal(const glm::vec3& V, float alpha, glm::vec2 u) {
  glm::vec3 Vh = glm::normalize(glm::vec3(alpha * V.x, alpha * V.y, V.z));
  float lengthSquared = Vh.x * Vh.x + Vh.y * Vh.y;
  glm::vec3 T1 = lengthSquared > 0.0f ? glm::vec3(-Vh.y, Vh.x, 0.0f) / std::sqrt(lengthSquared) : glm::vec3(1, 0, 0);
  glm::vec3 T2 = glm::cross(Vh, T1);
  float r = std::sqrt(u.x), phi = 2.0f * kPi * u.y;
  float t1 = r * std::cos(phi), t2 = r * std::sin(phi);
  float s = 0.5f * (1.0f + Vh.z);
  t2 = (1.0f - s) * std::sqrt(std::max(0.0f, 1.0f - t1 * t1)) + s * t2;
  glm::vec3 Nh = t1 * T1 + t2 * T2 + std::sqrt(std::max(0.0f, 1.0f - t1 * t1 - t2 * t2)) * Vh;
  return glm::normalize(glm::vec3(alpha * Nh.x, alpha * Nh.y, std::max(0.0f, Nh.z)));
}

// Solid-angle pdf of L = reflect(-V, H) when H is drawn by sampleGgxVisibleNormal: D_V(H) / (4 V.H)
// = G1(V) D(H) / (4 N.V).
inline float pdfGgxReflection(float NdotV, float NdotH, float alpha) {
  if (NdotV <= 0.0f || NdotH <= 0.0f) return 0.0f;
  return smithG1Ggx(NdotV, alpha) * gpu::distributionGgx(NdotH, alpha) / (4.0f * NdotV);
}

// Uniform point on a triangle as barycentric weights of its 2nd and 3rd vertex.
inline glm::vec2 sampleTriangle(glm::vec2 u) {
  float su = std::sqrt(u.x);
  return {su * (1.0f - u.y), su * u.y};
}

// Power heuristic with beta = 2 for two strategies, one sample each.
// In double: a tiny distant emitter's solid-angle pdf squared can overflow a float.
inline float powerHeuristic(float pdfChosen, float pdfOther) {
  double a = static_cast<double>(pdfChosen) * pdfChosen, b = static_cast<double>(pdfOther) * pdfOther;
  return a + b > 0.0 ? static_cast<float>(a / (a + b)) : 0.0f;
}

}  // namespace lucent::reference
