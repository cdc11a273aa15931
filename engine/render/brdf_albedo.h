// The glTF BRDF's directional albedo terms (glsl/shared/brdf.h says what the three are), integrated from the BRDF's
// own functions, and the table of them that the passes composing cone-traced light read (lib/brdf.glsl).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "glsl/shared/brdf.h"

namespace lucent {

// The terms at one NdotV and roughness, by a stratified quadrature of `strata`^2 directions per lobe: the specular
// lobe's through GGX visible normals (Heitz 2018), the diffuse lobe's cosine-weighted.
glm::vec3 brdfAlbedoTerms(float NdotV, float roughness, int strata);

// LUCENT_BRDF_TABLE_SIZE^2 texels (x, y, z: the terms; w 0), NdotV along rows, roughness down columns; integrated
// once per process.
const std::vector<glm::vec4>& brdfAlbedoTable();

}  // namespace lucent
