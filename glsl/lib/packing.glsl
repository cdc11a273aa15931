// Octahedral unit-vector encoding (Cigolle et al., "A Survey of Efficient Representations for Independent Unit
// Vectors", JCGT 2014): two numbers in [0,1] per normal, stored in 16-bit unorm channels (error < 1e-4 rad).
#pragma once

vec2 signNotZero(vec2 v) { return vec2(v.x >= 0.0 ? 1.0 : -1.0, v.y >= 0.0 ? 1.0 : -1.0); }

vec2 encodeOctahedral(vec3 n) {
  n /= abs(n.x) + abs(n.y) + abs(n.z);
  vec2 e = n.z >= 0.0 ? n.xy : (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return e * 0.5 + 0.5;
}

vec3 decodeOctahedral(vec2 e) {
  e = e * 2.0 - 1.0;
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * signNotZero(n.xy);
  return normalize(n);
}
