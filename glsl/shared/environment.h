// The environment map's parametrisation, one definition for the shaders and the reference tracer: an
// equirectangular (latitude-longitude) image of the radiance arriving from each direction, +Y up. For a unit world
// direction d: u = 0.5 + atan(d.x, -d.z) / (2 pi), so the image's middle column lies along -Z (where a glTF camera
// without rotation looks) and u grows towards +X; v = acos(d.y) / pi, so row 0 (the image's top) is straight up.
#pragma once

#include "shared/lang.h"

LUCENT_BEGIN_SHARED_CODE

LUCENT_FUNCTION vec2 environmentUv(vec3 d) {
  return vec2(0.5f + atan(d.x, -d.z) / (2.0f * PI), acos(clamp(d.y, -1.0f, 1.0f)) / PI);
}

LUCENT_END_SHARED
