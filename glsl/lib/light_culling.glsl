// Geometry shared by every light-culling pass (tiled deferred, Forward+ tiles, clusters): a light's reach as a
// view-space sphere, the view-space frustum of a screen rectangle between two view distances, and the tests of a
// sphere against it (side planes, distance range, the box around the slab, a 2.5D depth mask). All conservative:
// a test may keep a light that reaches no pixel of the cell, never drop one that reaches any.
#pragma once

// A light's reach as a sphere: centre (view space) and radius; radius < 0 means unbounded (directional, range 0).
vec4 lightSphere(GpuLight light) {
  if (int(light.directionType.w) == LUCENT_LIGHT_DIRECTIONAL || light.positionRange.w <= 0.0) return vec4(0, 0, 0, -1);
  return vec4((frame.view * vec4(light.positionRange.xyz, 1.0)).xyz, light.positionRange.w);
}

vec3 viewPoint(mat4 inverseProjection, vec2 ndc, float depth) {
  vec4 p = inverseProjection * vec4(ndc, depth, 1.0);
  return p.xyz / p.w;
}

// The view-space point on the ray through `ndc` at view distance `distanceAlong` (along -z); perspective or
// orthographic alike, from two points of the ray.
vec3 pointAtDistance(mat4 inverseProjection, vec2 ndc, float distanceAlong) {
  vec3 a = viewPoint(inverseProjection, ndc, 1.0), b = viewPoint(inverseProjection, ndc, 0.5);
  return a + (b - a) * ((distanceAlong + a.z) / (a.z - b.z));
}

// Side planes of the frustum through the NDC rectangle [lo, hi], from two fixed depths (the near plane and a
// farther one), so a rectangle whose surfaces all lie at one depth never gives a degenerate plane.
void rectanglePlanes(mat4 inverseProjection, vec2 lo, vec2 hi, out vec4 planes[4]) {
  vec2 corners[4] = vec2[4](lo, vec2(hi.x, lo.y), hi, vec2(lo.x, hi.y));
  vec3 nearCorners[4], farCorners[4];
  vec3 centre = vec3(0.0);
  for (int i = 0; i < 4; ++i) {
    nearCorners[i] = viewPoint(inverseProjection, corners[i], 1.0);
    farCorners[i] = viewPoint(inverseProjection, corners[i], 0.5);
    centre += nearCorners[i] + farCorners[i];
  }
  centre /= 8.0;
  for (int i = 0; i < 4; ++i) {
    vec3 a = nearCorners[i], b = nearCorners[(i + 1) % 4], c = farCorners[i];
    vec3 n = normalize(cross(b - a, c - a));
    if (dot(n, centre - a) < 0.0) n = -n;
    planes[i] = vec4(n, -dot(n, a));
  }
}

// The view-space box around the frustum of [lo, hi] between two view distances.
void rectangleBox(mat4 inverseProjection, vec2 lo, vec2 hi, float nearDistance, float farDistance, out vec3 boxMin,
                  out vec3 boxMax) {
  vec2 corners[4] = vec2[4](lo, vec2(hi.x, lo.y), hi, vec2(lo.x, hi.y));
  boxMin = vec3(1e30);
  boxMax = vec3(-1e30);
  for (int i = 0; i < 4; ++i) {
    vec3 a = pointAtDistance(inverseProjection, corners[i], nearDistance);
    vec3 b = pointAtDistance(inverseProjection, corners[i], farDistance);
    boxMin = min(boxMin, min(a, b));
    boxMax = max(boxMax, max(a, b));
  }
}

bool sphereInsidePlanes(vec4 sphere, vec4 planes[4]) {
  for (int p = 0; p < 4; ++p)
    if (dot(planes[p].xyz, sphere.xyz) + planes[p].w < -sphere.w) return false;
  return true;
}

bool sphereTouchesBox(vec4 sphere, vec3 boxMin, vec3 boxMax) {
  vec3 nearest = clamp(sphere.xyz, boxMin, boxMax);
  return dot(nearest - sphere.xyz, nearest - sphere.xyz) <= sphere.w * sphere.w;
}

// 2.5D culling (Harada 2012): 32 depth cells between a tile's nearest and farthest surface.
uint depthCell(float distanceAlong, float nearDistance, float farDistance) {
  float span = max(farDistance - nearDistance, 1e-20);
  return uint(clamp((distanceAlong - nearDistance) / span * 32.0, 0.0, 31.0));
}

// The depth cells a sphere spans.
uint sphereDepthMask(vec4 sphere, float nearDistance, float farDistance) {
  uint lo = depthCell(-sphere.z - sphere.w, nearDistance, farDistance);
  uint hi = depthCell(-sphere.z + sphere.w, nearDistance, farDistance);
  return (hi >= 31u ? 0xffffffffu : ((1u << (hi + 1u)) - 1u)) & ~((1u << lo) - 1u);
}
