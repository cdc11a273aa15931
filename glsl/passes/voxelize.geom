#version 450 core
// Voxelization, geometry stage: picks the axis along which the triangle's projection is largest, projects the
// triangle onto the plane across that axis (one pixel = one voxel), and for the geometry-shader conservative mode
// moves each edge outward by the pixel's half-diagonal (Hasselgren, Akenine-Moller, Ohlsson, "Conservative
// Rasterization", GPU Gems 2 ch. 42, as used by the OpenGL Insights voxelizer). The fragment stage clips the
// over-covering expanded triangle to the original's bounding box and covers the depth range the triangle spans
// inside each pixel column, so no voxel the triangle touches is missed.
#include "lib/voxel.glsl"
#include "lib/voxel_coverage.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

in VertexOut {
  vec3 world;
  vec3 normal;
  vec4 texcoord;
  vec4 oneMinusColor;
} gin[];

out GeometryOut {
  vec3 normal;
  vec4 texcoord;
  vec4 oneMinusColor;
  float depth;                // voxel units along the dominant axis
  flat vec4 boundsXY;         // triangle's 2D bounding box in pixels, grown by half a pixel (xy min, zw max)
  flat vec3 depthRange;       // x min, y max depth of the triangle; z half-extent of its depth over one pixel
  flat int axis;              // 0: X dominant, 1: Y, 2: Z
  flat vec3 corner0;          // the triangle in swizzled voxel units, for the exact overlap test
  flat vec3 corner1;
  flat vec3 corner2;
} gout;

void main() {
  vec3 v[3];
  for (int i = 0; i < 3; ++i) v[i] = worldToVoxel(gin[i].world);
  vec3 n = cross(v[1] - v[0], v[2] - v[0]);
  int axis = dominantAxis(n);
  vec3 s[3];
  for (int i = 0; i < 3; ++i) s[i] = voxelSwizzle(v[i], axis);
  vec3 sn = voxelSwizzle(n, axis);
  if (abs(sn.z) < 1e-20) return;  // zero-area triangle
  // Depth on the triangle's plane: d(x, y) = s0.z + gx (x - s0.x) + gy (y - s0.y), |gx|, |gy| <= 1.
  float gx = -sn.x / sn.z, gy = -sn.y / sn.z;
  vec2 q[3] = vec2[3](s[0].xy, s[1].xy, s[2].xy);
  vec2 lo = min(q[0], min(q[1], q[2])) - 0.5, hi = max(q[0], max(q[1], q[2])) + 0.5;
  vec3 range = vec3(min(s[0].z, min(s[1].z, s[2].z)), max(s[0].z, max(s[1].z, s[2].z)), 0.5 * (abs(gx) + abs(gy)));

  vec2 outQ[3] = q;
  if (voxel.modes.x == LUCENT_CONSERVATIVE_GEOMETRY_SHADER) {
    float area = (q[1].x - q[0].x) * (q[2].y - q[0].y) - (q[2].x - q[0].x) * (q[1].y - q[0].y);
    float orientation = area >= 0.0 ? 1.0 : -1.0;
    vec3 lines[3];
    for (int i = 0; i < 3; ++i) {
      vec2 a = q[i], b = q[(i + 1) % 3];
      vec2 e = (b - a) * orientation;
      vec3 line = vec3(e.y, -e.x, 0.0);  // outward normal of a counter-clockwise edge
      line.z = -dot(line.xy, a);
      line.z -= 0.5 * (abs(line.x) + abs(line.y));  // push out by the pixel's half-diagonal along the normal
      lines[i] = line;
    }
    for (int i = 0; i < 3; ++i) {
      vec3 p = cross(lines[(i + 2) % 3], lines[i]);  // vertex i lies on edges i-1 and i
      outQ[i] = abs(p.z) > 1e-12 ? p.xy / p.z : q[i];
    }
  }
  float resolution = voxel.volume.x;
  for (int i = 0; i < 3; ++i) {
    gout.normal = gin[i].normal;
    gout.texcoord = gin[i].texcoord;
    gout.oneMinusColor = gin[i].oneMinusColor;
    gout.depth = s[0].z + gx * (outQ[i].x - s[0].x) + gy * (outQ[i].y - s[0].y);
    gout.boundsXY = vec4(lo, hi);
    gout.depthRange = range;
    gout.axis = axis;
    gout.corner0 = s[0];
    gout.corner1 = s[1];
    gout.corner2 = s[2];
    gl_Position = vec4(outQ[i] / resolution * 2.0 - 1.0, 0.5, 1.0);
    EmitVertex();
  }
  EndPrimitive();
}
