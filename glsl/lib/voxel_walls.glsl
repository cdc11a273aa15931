// Thin walls (voxel.thinWalls): what keeps a cone's coarse samples on its own side of a wall thinner than their
// footprint, so a sealed room next to a lit one stays dark (docs/ACCURACY.md, "Thin walls").
//
// Without it light crosses a wall two voxels thick three ways: a directional texel that holds both of the wall's
// faces averages them sideways (the volumes integrate along one axis only); trilinear filtering mixes a texel with
// its neighbour on the far side of the wall; and an oblique cone passes through, because a wall across x is opaque
// only to the x volume, which the direction blend weighs by d.x^2. The walls pass (glsl/passes/voxel_walls.comp)
// marks, on every directional level, the slabs a cone must not see through, and cone samples
// (glsl/lib/cone_trace.glsl) read one flag word per mip level:
// - a slab is a wall with faces on both sides: a surface facing -axis with one facing +axis above it, each within
//   two voxels of the plane between them. A single wall between a room and empty space is no slab (nothing is
//   hidden behind it that matters), nor is a solid thicker than four voxels.
// - separated: the slab stands at the boundary between a texel and its neighbour. A sample whose trilinear filter
//   would reach the neighbour reads its own texel's centre along that axis (its footprint keeps its size), and a
//   cone whose axis passes the boundary has hit the slab: the sample becomes the near face, opaque.
// - straddled: the texel holds the slab, with plane q between its faces (or a child holds it). The sample keeps
//   its opacity and takes its colour per unit opacity from the directional volume that looks across the slab from
//   the sample's side (front to back: the near face hides the far one); it does not reach past the slab; and a cone
//   whose axis passes the plane has hit it. The same colour rule holds where the filter reaches a straddled texel.
// Separation and straddling are gathered over the 3x3 texels beside a texel across the axis (the filter reaches
// them), the hit test is not, but looks in the previous sample's texel row too.
//
// Voxels: a voxel is a wall along axis i when its surface blocks most of the voxel's i-rays: |n_i| / (sum of the
// other two |n|) >= LUCENT_WALL_THRESHOLD for its averaged normal n (a floor is no wall along x; where a wall meets
// a floor the voxel is both; a voxel whose opposite faces cancel, a wall one voxel thick, is none: its light leaks at
// the base level, which no flag here removes). On level 0 (two voxels) a facing counts in a layer where at least two
// of its four voxels are such walls; above, a half counts where any of its four children does, so a slab that
// covers part of a coarse texel's face (the dividing wall where a coarse texel reaches past the room) still
// separates.
//
// Encodings. Walls volume (RG32UI, the directional volumes' size and levels):
//   x: 2 bits per (axis, side, facing), see wallNearShift: how far inside the texel's low or high face along the axis
//      the nearest wall facing -axis or +axis lies, 0 or 1 voxel, 2 for none so near
//   y: per axis i, 9 bits from 9 i: bit 0 straddled, bits 1..8 the plane q
// Wall flags volume (RG32UI, same size and levels):
//   x: per axis i 6 bits from 10 i: bit 0 separated from the low neighbour, 1 from the high one, 2 the low neighbour
//      straddled, 3 the high one, 4 straddled (this texel or one beside it across the axis), 5 this texel itself
//      straddled (what a crossing is tested against); bits 0..4 gathered over the 3x3 texels beside it
//   y: bits 2 i and 2 i + 1: a cone crossing the low / high boundary along axis i hits a slab (this texel's row
//      only); bits 8 + 8 i: the plane q along axis i, (q + 0.5) / 256 of the texel (this texel's, else the one
//      beside it that is straddled)
#pragma once
#include "shared/voxel.h"

#define LUCENT_WALL_SEPARATED_LOW 1u
#define LUCENT_WALL_SEPARATED_HIGH 2u
#define LUCENT_WALL_NEIGHBOUR_STRADDLED_LOW 4u
#define LUCENT_WALL_NEIGHBOUR_STRADDLED_HIGH 8u
#define LUCENT_WALL_STRADDLED 16u
#define LUCENT_WALL_OWN_STRADDLED 32u

// Walls volume x: 2 bits from 2 (4 axis + 2 side + facing): how far inside the texel's low (side 0) or high face
// along the axis the nearest wall facing -axis (facing 0) or +axis lies, in voxels: 0, 1, or 2 for none so near.
int wallNearShift(int axis, int side, int facing) { return 2 * (4 * axis + 2 * side + facing); }
int wallNear(uint x, int axis, int side, int facing) { return int((x >> wallNearShift(axis, side, facing)) & 3u); }
uint wallStraddle(uint y, int axis) { return (y >> (9 * axis)) & 511u; }  // bit 0 straddled, bits 1..8 q
uint wallAxisFlags(uint flags, int axis) { return (flags >> (10 * axis)) & 63u; }
// The wall plane of a (straddled) texel along the axis, in [0, 1] across it, from its wall flags.
float wallPlane(uvec2 flags, int axis) {
  return (float((flags.y >> (8 + 8 * axis)) & 255u) + 0.5) / float(LUCENT_WALL_PLANE_STEPS);
}
