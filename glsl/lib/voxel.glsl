// Voxel volume addressing and the RGBA8-in-r32ui encoding shared by the voxel passes.
#pragma once
#include "shared/bindings.h"
#include "shared/voxel.h"

layout(std140, binding = LUCENT_UBO_VOXEL) uniform VoxelBlock { VoxelUniforms voxel; };

float voxelSize() { return voxel.volumeMin.w; }
int voxelResolution() { return int(voxel.volume.x); }
vec3 worldToVoxel(vec3 world) { return (world - voxel.volumeMin.xyz) / voxel.volumeMin.w; }  // [0, resolution]
vec3 voxelCenterWorld(ivec3 v) { return voxel.volumeMin.xyz + (vec3(v) + 0.5) * voxel.volumeMin.w; }
vec3 worldToVolumeUvw(vec3 world) { return (world - voxel.volumeMin.xyz) / voxel.volume.z; }  // [0, 1]

// A present page-table entry's place in its pool, in bricks (shared/voxel.h: voxel.storage = bricks).
ivec3 brickPlace(uint page) {
  uint mask = (1u << LUCENT_BRICK_COORD_BITS) - 1u;
  return ivec3(page & mask, (page >> LUCENT_BRICK_COORD_BITS) & mask, (page >> (2 * LUCENT_BRICK_COORD_BITS)) & mask);
}

// RGBA8 packed in one uint: rgb in [0, 255] (8 bits each, bits 0..23), fragment count in alpha (bits 24..31).
uint packVoxelValue(vec3 rgb255, uint count) {
  uvec3 c = uvec3(clamp(rgb255, 0.0, 255.0) + 0.5);
  return c.r | (c.g << 8) | (c.b << 16) | (min(count, 255u) << 24);
}
vec4 unpackVoxelValue(uint bits) {
  return vec4(float(bits & 255u), float((bits >> 8) & 255u), float((bits >> 16) & 255u), float(bits >> 24));
}
vec3 voxelColor(uint bits) { return unpackVoxelValue(bits).rgb / 255.0; }
bool voxelOccupied(uint bits) { return (bits >> 24) != 0u; }
