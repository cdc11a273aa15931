// The BRDF's directional albedo terms (glsl/shared/brdf.h, render/brdf_albedo.h) against a brute-force quadrature
// of the BRDF itself (evaluateBrdfCosine over a fine grid of the hemisphere, no importance sampling) and against the
// mirror's closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "glsl/shared/brdf.h"
#include "render/brdf_albedo.h"

namespace lucent {
namespace {

// The integral of evaluateBrdfCosine over the hemisphere for view angle acos(NdotV): midpoints of `n` x 4n cells in
// (t, phi) with cos theta = 1 - t^2 (cells of solid angle 2 t dt dphi, finer towards the normal, where a lobe seen
// from above peaks). With metallic 1 and base colour (1, 0, 0), f0 = (1, 0, 0):
// red is the specular lobe's x + y and green its y; with metallic 0 and base colour (1, 0, 0), red minus green is
// the diffuse lobe's (1 - 0.04) z.
glm::dvec3 bruteForce(float NdotV, float roughness, float metallic, int n) {
  glm::vec3 N(0, 0, 1), V(std::sqrt(1.0f - NdotV * NdotV), 0, NdotV);
  glm::dvec3 sum(0.0);
  for (int i = 0; i < n; ++i) {
    double t = (i + 0.5) / n, c = 1.0 - t * t, s = std::sqrt(1.0 - c * c);
    for (int j = 0; j < 4 * n; ++j) {
      double phi = 2.0 * std::numbers::pi * (j + 0.5) / (4 * n);
      glm::vec3 L(static_cast<float>(s * std::cos(phi)), static_cast<float>(s * std::sin(phi)), static_cast<float>(c));
      sum += 2.0 * t * glm::dvec3(gpu::evaluateBrdfCosine(N, V, L, glm::vec3(1, 0, 0), metallic, roughness));
    }
  }
  return sum * (2.0 * std::numbers::pi / (4.0 * n * n));  // dt dphi
}

TEST(BrdfAlbedo, TermsMatchABruteForceIntegralOfTheBrdf) {
  // The table's quadrature (32^2 directions a lobe) against a 300 x 1200 grid, rough enough that the grid resolves
  // the specular peak (alpha = roughness^2 >= 0.09; the grid agrees with 600 x 2400 within 1e-4 there).
  for (float roughness : {0.3f, 0.6f, 1.0f}) {
    for (float NdotV : {0.05f, 0.3f, 0.7f, 1.0f}) {
      SCOPED_TRACE(testing::Message() << "roughness " << roughness << ", N.V " << NdotV);
      glm::vec3 t = brdfAlbedoTerms(NdotV, roughness, 32);
      glm::dvec3 metal = bruteForce(NdotV, roughness, 1.0f, 300);
      glm::dvec3 dielectric = bruteForce(NdotV, roughness, 0.0f, 300);
      EXPECT_NEAR(t.x + t.y, metal.x, 0.01 * metal.x);
      EXPECT_NEAR(t.y, metal.y, 0.01 * metal.x);  // within 1 % of the lobe
      EXPECT_NEAR(0.96 * t.z, dielectric.x - dielectric.y, 0.01 * (dielectric.x - dielectric.y));
      // Nothing reflects more than arrives.
      EXPECT_LE(t.x + t.y, 1.0f);
      EXPECT_LE(t.z, 1.0f);
    }
  }
}

TEST(BrdfAlbedo, AMirrorReflectsSchlicksFresnelOfTheViewAngle) {
  // At the smallest alpha (2e-3) H is the normal: the specular lobe reflects F(N.V) = f0 (1 - Fc) + Fc, Fc = (1 -
  // N.V)^5, all of it but the masking of the grazing views.
  for (float NdotV : {0.2f, 0.5f, 0.8f, 1.0f}) {
    SCOPED_TRACE(NdotV);
    glm::vec3 t = brdfAlbedoTerms(NdotV, 0.0f, 32);
    double fc = std::pow(1.0 - NdotV, 5.0);
    EXPECT_NEAR(t.x, 1.0 - fc, 2e-3);
    EXPECT_NEAR(t.y, fc, 2e-3);
  }
}

TEST(BrdfAlbedo, TheTableHoldsTheTermsAtItsTexels) {
  // Texel (i, j) is N.V = i / (N - 1), roughness = j / (N - 1): the mapping lib/brdf.glsl reads it by.
  const std::vector<glm::vec4>& table = brdfAlbedoTable();
  constexpr int n = LUCENT_BRDF_TABLE_SIZE;
  ASSERT_EQ(table.size(), static_cast<size_t>(n * n));
  for (auto [i, j] : {std::pair{0, 0}, {n - 1, 0}, {0, n - 1}, {n - 1, n - 1}, {5, 17}, {20, 3}}) {
    glm::vec3 t = brdfAlbedoTerms(static_cast<float>(i) / (n - 1), static_cast<float>(j) / (n - 1), 32);
    glm::vec4 texel = table[static_cast<size_t>(j) * n + i];
    EXPECT_EQ(glm::vec3(texel), t) << i << ", " << j;
  }
}

}  // namespace
}  // namespace lucent
