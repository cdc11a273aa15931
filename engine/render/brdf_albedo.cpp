#include "render/brdf_albedo.h"

#include <algorithm>
#include <cmath>

#include "reference/sampling.h"

namespace lucent {

namespace {

// Strata per axis of the table's quadrature: 32^2 directions per lobe keep the terms within 1 % of a brute-force
// integral (tests/unit/brdf_albedo_test.cpp; the worst at low roughness, where the visible normals' midpoints
// converge slowest), the whole table 2 M samples.
constexpr int kTableStrata = 32;

}  // namespace

glm::vec3 brdfAlbedoTerms(float NdotV, float roughness, int strata) {
  // evaluateBrdfCosine's clamp: grazing views keep the visibility term finite.
  float mu = std::max(NdotV, 1e-4f);
  float alpha = gpu::alphaFromRoughness(roughness);
  glm::vec3 V(std::sqrt(std::max(0.0f, 1.0f - mu * mu)), 0.0f, mu);
  double a = 0.0, b = 0.0, c = 0.0;
  float g1 = reference::smithG1Ggx(mu, alpha);
  for (int i = 0; i < strata; ++i) {
    for (int j = 0; j < strata; ++j) {
      glm::vec2 u((static_cast<float>(i) + 0.5f) / static_cast<float>(strata),
                  (static_cast<float>(j) + 0.5f) / static_cast<float>(strata));
      // Specular: H drawn from the visible normals, pdf(L) = G1(V) D / (4 N.V), so f cos / pdf = F G2 / G1(V)
      // with G2 = Vis 4 N.L N.V.
      glm::vec3 H = reference::sampleGgxVisibleNormal(V, alpha, u);
      float VdotH = std::max(glm::dot(V, H), 0.0f);
      glm::vec3 L = 2.0f * VdotH * H - V;
      if (L.z > 0.0f && g1 > 0.0f) {
        float weight = gpu::visibilitySmithGgxCorrelated(L.z, mu, alpha) * 4.0f * L.z * mu / g1;
        float fc = std::pow(1.0f - VdotH, 5.0f);
        a += weight * (1.0f - fc);
        b += weight * fc;
      }
      // Diffuse: cosine-weighted L, pdf cos / pi, so (1 - Fc) cos / pi / pdf = 1 - Fc.
      glm::vec3 Ld = reference::sampleCosineHemisphere(u);
      glm::vec3 Hd = glm::normalize(V + Ld);
      c += 1.0 - std::pow(1.0 - std::max(glm::dot(V, Hd), 0.0f), 5.0);
    }
  }
  double n = static_cast<double>(strata) * strata;
  return glm::vec3(static_cast<float>(a / n), static_cast<float>(b / n), static_cast<float>(c / n));
}

const std::vector<glm::vec4>& brdfAlbedoTable() {
  static const std::vector<glm::vec4> table = [] {
    constexpr int n = LUCENT_BRDF_TABLE_SIZE;
    std::vector<glm::vec4> t(static_cast<size_t>(n) * n);
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        t[static_cast<size_t>(j) * n + i] = glm::vec4(
            brdfAlbedoTerms(static_cast<float>(i) / (n - 1), static_cast<float>(j) / (n - 1), kTableStrata), 0.0f);
    return t;
  }();
  return table;
}

}  // namespace lucent
