#include "voxel/cone_sets.h"

#include <cmath>
#include <map>
#include <numbers>

namespace lucent {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

glm::vec3 fromPolar(float zenith, float azimuth) {
  return {std::sin(zenith) * std::cos(azimuth), std::sin(zenith) * std::sin(azimuth), std::cos(zenith)};
}

// Rings of cones: (count, zenith angle in degrees) per ring, the first ring's cones starting at azimuth 0 and each
// further ring offset by half a step so neighbouring rings interleave.
DiffuseCones makeRings(std::initializer_list<std::pair<int, float>> rings) {
  DiffuseCones set;
  float offset = 0.0f;
  for (auto [count, zenithDegrees] : rings) {
    for (int i = 0; i < count; ++i)
      set.axes.push_back(fromPolar(zenithDegrees * kPi / 180.0f,
                                   offset + 2.0f * kPi * static_cast<float>(i) / static_cast<float>(count)));
    offset += kPi / static_cast<float>(count);
  }
  // Solid angle 2 pi / n per cone: 2 pi (1 - cos h) = 2 pi / n.
  set.halfAngle = std::acos(1.0f - 1.0f / static_cast<float>(set.axes.size()));

  // Voronoi cosine weights by midpoint quadrature over the hemisphere in (cos theta, phi), where the solid-angle
  // element is d(cos theta) d(phi): 512 x 2048 cells, error well below 1e-4 of pi.
  const int rows = 512, columns = 2048;
  std::vector<double> weights(set.axes.size(), 0.0);
  for (int r = 0; r < rows; ++r) {
    double cosTheta = (r + 0.5) / rows;
    double sinTheta = std::sqrt(1.0 - cosTheta * cosTheta);
    for (int c = 0; c < columns; ++c) {
      double phi = 2.0 * std::numbers::pi * (c + 0.5) / columns;
      glm::dvec3 d(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
      size_t nearest = 0;
      double best = -2.0;
      for (size_t i = 0; i < set.axes.size(); ++i) {
        double cosine = glm::dot(d, glm::dvec3(set.axes[i]));
        if (cosine > best) best = cosine, nearest = i;
      }
      weights[nearest] += cosTheta;
    }
  }
  double cell = (1.0 / rows) * (2.0 * std::numbers::pi / columns);
  for (double w : weights) set.weights.push_back(static_cast<float>(w * cell));
  return set;
}

}  // namespace

int coneCount(ConeSet set) {
  switch (set) {
    case ConeSet::four:
      return 4;
    case ConeSet::six:
      return 6;
    case ConeSet::nine:
      return 9;
    default:
      return 16;
  }
}

const DiffuseCones& diffuseCones(ConeSet set) {
  static std::map<ConeSet, DiffuseCones> cache;
  auto it = cache.find(set);
  if (it != cache.end()) return it->second;
  DiffuseCones cones;
  switch (set) {
    case ConeSet::four:
      cones = makeRings({{4, 45.0f}});
      break;
    case ConeSet::six:
      cones = makeRings({{1, 0.0f}, {5, 60.0f}});
      break;  // the seed design's set: 60-degree cones
    case ConeSet::nine:
      cones = makeRings({{1, 0.0f}, {8, 55.0f}});
      break;
    case ConeSet::sixteen:
      cones = makeRings({{1, 0.0f}, {6, 36.0f}, {9, 70.0f}});
      break;
  }
  if (set == ConeSet::six) cones.halfAngle = kPi / 6.0f;  // exactly 60-degree apertures, as in the seed design
  return cache.emplace(set, std::move(cones)).first->second;
}

}  // namespace lucent
