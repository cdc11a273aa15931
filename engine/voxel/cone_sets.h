// Diffuse cone sets: axes in tangent space (z = normal) and the weight of each cone, where the weights integrate the
// cosine lobe: weight_i = integral of cos(theta) over the hemisphere directions nearer cone i's axis than any other
// (a Voronoi partition of the hemisphere), so the weights sum to pi and a uniform radiance L gives irradiance pi L.
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "render/settings.h"

namespace lucent {

struct DiffuseCones {
  std::vector<glm::vec3> axes;  // unit, tangent space
  std::vector<float> weights;   // sum = pi
  float halfAngle = 0.0f;       // radians: each cone covers about 2 pi / count steradians
};

int coneCount(ConeSet set);
const DiffuseCones& diffuseCones(ConeSet set);  // computed once per set

}  // namespace lucent
