// Anisotropic voxel mipmaps: a parent texel seen along direction d is its 2x2x2 children composited front to back
// along d (premultiplied colour: c = c_front + (1 - a_front) c_back, a likewise), averaged over the four pairs
// across d. Directions: 0 +X, 1 -X, 2 +Y, 3 -Y, 4 +Z, 5 -Z (the direction a cone travels).
#pragma once

vec4 compositeFrontToBack(vec4 front, vec4 back) { return front + (1.0 - front.a) * back; }

// The travel vector of direction index `direction`.
vec3 directionVector(int direction) {
  vec3 d = vec3(0.0);
  d[direction / 2] = (direction & 1) == 1 ? -1.0 : 1.0;
  return d;
}

// children[i] with i = x + 2 y + 4 z.
vec4 integrateChildren(vec4 children[8], int direction) {
  int axis = direction / 2;
  bool negative = (direction & 1) == 1;
  vec4 sum = vec4(0.0);
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) {
      ivec3 nearChild = axis == 0 ? ivec3(0, a, b) : axis == 1 ? ivec3(a, 0, b) : ivec3(a, b, 0);
      ivec3 farChild = nearChild;
      farChild[axis] = 1;
      if (negative) {
        nearChild[axis] = 1;
        farChild[axis] = 0;
      }
      vec4 front = children[nearChild.x + 2 * nearChild.y + 4 * nearChild.z];
      vec4 back = children[farChild.x + 2 * farChild.y + 4 * farChild.z];
      sum += compositeFrontToBack(front, back);
    }
  return sum * 0.25;
}
