#version 450 core
// Thin walls (glsl/lib/voxel_walls.glsl says what is stored and why). Three variants, one dispatch per level each:
//   LUCENT_WALLS_BASE   walls volume level 0 from the full-resolution albedo (occupancy) and normal volumes
//   (default)           walls volume level L from its level L-1
//   LUCENT_WALLS_FLAGS  wall flags of level L from the walls volume's level L: the texel's 3x3x3 neighbourhood
#include "lib/voxel_bricks.glsl"
#include "lib/voxel_walls.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

#ifdef LUCENT_WALLS_FLAGS

layout(binding = LUCENT_TEX_VOXEL_SOURCE) uniform usampler3D walls;
layout(binding = LUCENT_IMG_VOXEL_WALLS_OUT, rg32ui) uniform writeonly uimage3D outFlags;
layout(location = LUCENT_LOC_SOURCE_LEVEL) uniform int level;

// Texels `upper` and `lower` (its low neighbour along the axis) are separated when each holds a wall within two
// voxels of the face they share, lower's facing -axis and upper's +axis: a slab's two faces stand between their
// centres, a space on either side. A single wall between a room and empty space separates nothing worth the move.
bool separated(uint upper, uint lower, int axis) {
  return wallNear(upper, axis, 0, 1) < 2 && wallNear(lower, axis, 1, 0) < 2;
}

// The walls words of the 3x3x3 neighbourhood, (1, 1, 1) the texel itself; outside the volume nothing.
uvec2 around[27];
uvec2 wallsAt(ivec3 o) { return around[o.x + 3 * o.y + 9 * o.z]; }

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID);
  ivec3 size = imageSize(outFlags);
  if (any(greaterThanEqual(p, size))) return;
  for (int i = 0; i < 27; ++i) {
    ivec3 q = p + ivec3(i % 3, (i / 3) % 3, i / 9) - 1;
    around[i] = all(greaterThanEqual(q, ivec3(0))) && all(lessThan(q, size)) ? texelFetch(walls, q, level).xy : uvec2(0u);
  }
  uint flags = 0u, hits = 0u;
  for (int axis = 0; axis < 3; ++axis) {
    ivec3 e = ivec3(0);
    e[axis] = 1;
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    // The filter reaches a lateral neighbour on either side (and the diagonal): a wall between the texel and its
    // neighbour along the axis counts if it stands in any of the 3x3 rows beside it too. Near a wall's end (a door,
    // a corner where it meets another wall) a sample then keeps to its side a texel early.
    uint f = 0u, plane = 0u;
    bool ownStraddled = false;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        ivec3 c = ivec3(1);
        c[u] = a;
        c[v] = b;
        uvec2 here = wallsAt(c), low = wallsAt(c - e), high = wallsAt(c + e);
        if (separated(here.x, low.x, axis)) f |= LUCENT_WALL_SEPARATED_LOW;
        if (separated(high.x, here.x, axis)) f |= LUCENT_WALL_SEPARATED_HIGH;
        if ((wallStraddle(low.y, axis) & 1u) != 0u) f |= LUCENT_WALL_NEIGHBOUR_STRADDLED_LOW;
        if ((wallStraddle(high.y, axis) & 1u) != 0u) f |= LUCENT_WALL_NEIGHBOUR_STRADDLED_HIGH;
        uint straddle = wallStraddle(here.y, axis);
        bool centre = a == 1 && b == 1;
        if ((straddle & 1u) != 0u && (centre || (f & LUCENT_WALL_STRADDLED) == 0u) && !ownStraddled) {
          f |= LUCENT_WALL_STRADDLED;
          plane = straddle >> 1;  // the texel's own plane, else a neighbour's
          ownStraddled = centre;
        }
      }
    if (ownStraddled) f |= LUCENT_WALL_OWN_STRADDLED;
    // What a cone whose axis passes the boundary hits: the same, in this texel's own row (not gathered).
    uvec2 here = wallsAt(ivec3(1)), low = wallsAt(ivec3(1) - e), high = wallsAt(ivec3(1) + e);
    if (separated(here.x, low.x, axis)) hits |= 1u << (2 * axis);
    if (separated(high.x, here.x, axis)) hits |= 2u << (2 * axis);
    flags |= f << (10 * axis);
    hits |= plane << (8 + 8 * axis);
  }
  imageStore(outFlags, p, uvec4(flags, hits, 0u, 0u));
}

#else

#ifdef LUCENT_WALLS_BASE
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform readonly uimage3D voxelNormal;
int sourceLevelOf() { return 0; }  // level 0 is two voxels wide
#else
layout(binding = LUCENT_TEX_VOXEL_SOURCE) uniform usampler3D walls;
layout(location = LUCENT_LOC_SOURCE_LEVEL) uniform int sourceLevel;
int sourceLevelOf() { return sourceLevel + 1; }  // this level: 2^(level + 1) voxels wide
#endif
layout(binding = LUCENT_IMG_VOXEL_WALLS_OUT, rg32ui) uniform writeonly uimage3D outWalls;

void main() {
  ivec3 p = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(p, imageSize(outWalls)))) return;
  // The 2x2x2 children, i = x + 2 y + 4 z: their near-wall codes (the walls volume's x) and straddle words.
  uint nears[8], straddles[8];
#ifdef LUCENT_WALLS_BASE
  // Per voxel, the axes along which it is a wall (bit axis) and which way it faces (bit 3 + axis: +axis).
  uint voxelWalls[8];
#endif
  for (int i = 0; i < 8; ++i) {
    ivec3 c = 2 * p + ivec3(i & 1, (i >> 1) & 1, i >> 2);
#ifdef LUCENT_WALLS_BASE
    ivec3 at = voxelAddress(c);
    uint albedo = imageLoad(voxelAlbedo, at).r;
    // A plane with normal n through a voxel blocks about |n_x| / (|n_y| + |n_z|) of its rays along x (all of them
    // from 45 degrees on); a voxel where a wall meets a floor blocks both. The averaged normal is ~0 where opposite
    // faces share the voxel: no wall there (a wall one voxel thick leaks at the base level, which nothing here fixes).
    vec3 n = voxelColor(imageLoad(voxelNormal, at).r) * 2.0 - 1.0, a = abs(n);
    bool surface = voxelOccupied(albedo) && length(n) >= 0.25;
    vec3 w = surface ? a / max(vec3(a.y + a.z, a.x + a.z, a.x + a.y), vec3(1e-4)) : vec3(0.0);
    voxelWalls[i] = 0u;
    for (int axis = 0; axis < 3; ++axis)
      if (w[axis] >= LUCENT_WALL_THRESHOLD) voxelWalls[i] |= (1u << axis) | (n[axis] > 0.0 ? 8u << axis : 0u);
    nears[i] = 0u;
    straddles[i] = 0u;
#else
    uvec2 t = texelFetch(walls, c, sourceLevel).xy;
    nears[i] = t.x;
    straddles[i] = t.y;
#endif
  }
  uint near = 0u, straddle = 0u;
  for (int axis = 0; axis < 3; ++axis) {
    // Per facing (0: surfaces facing -axis, 1: +axis), the distance in voxels (0 or 1; 2: none) of the nearest such
    // wall from the texel's low face, from its centre below and above, and from its high face.
    ivec2 atLow = ivec2(2), belowCentre = ivec2(2), aboveCentre = ivec2(2), atHigh = ivec2(2);
#ifdef LUCENT_WALLS_BASE
    // Two voxel layers: a facing counts in a layer where at least two of its four voxels are such walls.
    ivec2 layer0 = ivec2(0), layer1 = ivec2(0);
    for (int i = 0; i < 8; ++i) {
      uint v = voxelWalls[i];
      if ((v & (1u << axis)) == 0u) continue;
      int facing = (v & (8u << axis)) != 0u ? 1 : 0;
      if (((i >> axis) & 1) == 0) layer0[facing] += 1;
      else layer1[facing] += 1;
    }
    for (int facing = 0; facing < 2; ++facing) {
      bool in0 = layer0[facing] >= 2, in1 = layer1[facing] >= 2;
      atLow[facing] = in0 ? 0 : in1 ? 1 : 2;
      atHigh[facing] = in1 ? 0 : in0 ? 1 : 2;
      belowCentre[facing] = in0 ? 0 : 2;
      aboveCentre[facing] = in1 ? 0 : 2;
    }
#else
    for (int i = 0; i < 8; ++i) {
      if (((i >> axis) & 1) != 0) continue;
      int far = i | (1 << axis);
      for (int facing = 0; facing < 2; ++facing) {
        atLow[facing] = min(atLow[facing], wallNear(nears[i], axis, 0, facing));
        belowCentre[facing] = min(belowCentre[facing], wallNear(nears[i], axis, 1, facing));
        aboveCentre[facing] = min(aboveCentre[facing], wallNear(nears[far], axis, 0, facing));
        atHigh[facing] = min(atHigh[facing], wallNear(nears[far], axis, 1, facing));
      }
    }
#endif
    for (int facing = 0; facing < 2; ++facing) {
      near |= uint(atLow[facing]) << wallNearShift(axis, 0, facing);
      near |= uint(atHigh[facing]) << wallNearShift(axis, 1, facing);
    }
    // Straddled: a slab's two faces within two voxels of the centre, the low one facing -axis and the high one
    // +axis; the plane midway between their voxels' centres. Else a straddled child's plane.
    uint s = 0u;
    if (belowCentre[0] < 2 && aboveCentre[1] < 2) {
      float voxels = float(2 << sourceLevelOf());  // this texel's size in voxels
      float plane = 0.5 + float(aboveCentre[1] - belowCentre[0]) * 0.5 / voxels;
      s = 1u | (uint(clamp(plane * float(LUCENT_WALL_PLANE_STEPS), 0.0, float(LUCENT_WALL_PLANE_STEPS - 1))) << 1);
    } else {
      for (int i = 0; i < 8; ++i) {
        uint child = wallStraddle(straddles[i], axis);
        if ((child & 1u) == 0u) continue;
        uint side = uint((i >> axis) & 1);
        s = 1u | (((side * uint(LUCENT_WALL_PLANE_STEPS) + (child >> 1)) >> 1) << 1);
        break;
      }
    }
    straddle |= s << (9 * axis);
  }
  imageStore(outWalls, p, uvec4(near, straddle, 0u, 0u));
}

#endif
