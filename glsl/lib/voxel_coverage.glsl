// What both voxelizers share (the rasterizer's voxelize.geom/.frag and the compute voxelizer voxelize_compute.comp): the
// dominant-axis projection and the exact triangle/voxel overlap test.
#pragma once

// The axis along which a triangle of normal n projects largest: 0 X, 1 Y, 2 Z.
int dominantAxis(vec3 n) {
  vec3 a = abs(n);
  return a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
}

// Voxel coordinates reordered so the dominant axis comes last (z: depth, xy: the projection plane), and back.
vec3 voxelSwizzle(vec3 p, int axis) { return axis == 0 ? p.yzx : axis == 1 ? p.zxy : p; }
ivec3 voxelUnswizzle(ivec3 s, int axis) { return axis == 0 ? s.zxy : axis == 1 ? s.yzx : s; }

// Triangle / unit-box overlap by the separating axis theorem (Akenine-Moller, "Fast 3D Triangle-Box Overlap
// Testing", 2001): the 3 box normals, the triangle normal and the 9 edge-cross-axis directions.
bool separatedOn(vec3 axis, vec3 v0, vec3 v1, vec3 v2) {
  float p0 = dot(v0, axis), p1 = dot(v1, axis), p2 = dot(v2, axis);
  float r = 0.5 * (abs(axis.x) + abs(axis.y) + abs(axis.z)) * (1.0 + 1e-5);  // a hair wider than the box
  return min(p0, min(p1, p2)) > r || max(p0, max(p1, p2)) < -r;
}

// Whether the triangle (corners in the same voxel units as `voxel`, any consistent axis order) touches the voxel.
bool triangleOverlapsVoxel(ivec3 voxel, vec3 corner0, vec3 corner1, vec3 corner2) {
  vec3 c = vec3(voxel) + 0.5;
  vec3 v0 = corner0 - c, v1 = corner1 - c, v2 = corner2 - c;
  vec3 e0 = v1 - v0, e1 = v2 - v1, e2 = v0 - v2;
  if (separatedOn(vec3(1, 0, 0), v0, v1, v2) || separatedOn(vec3(0, 1, 0), v0, v1, v2) ||
      separatedOn(vec3(0, 0, 1), v0, v1, v2) || separatedOn(cross(e0, e1), v0, v1, v2))
    return false;
  vec3 edges[3] = vec3[3](e0, e1, e2);
  for (int i = 0; i < 3; ++i) {
    if (separatedOn(cross(vec3(1, 0, 0), edges[i]), v0, v1, v2)) return false;
    if (separatedOn(cross(vec3(0, 1, 0), edges[i]), v0, v1, v2)) return false;
    if (separatedOn(cross(vec3(0, 0, 1), edges[i]), v0, v1, v2)) return false;
  }
  return true;
}
