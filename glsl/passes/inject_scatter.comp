#version 450 core
// Radiance injection, the seed design's method (a): every texel of a light's shadow map is unprojected to the world
// point it saw, and the voxel holding that point is marked visible from the light (one bit per light). The shading
// pass (inject_shade.comp) then lights marked voxels. Voxels that no texel lands on stay dark: the shadow map must
// out-resolve the volume as seen from the light.
#include "lib/common.glsl"
#include "lib/voxel_bricks.glsl"

layout(local_size_x = LUCENT_SCATTER_GROUP, local_size_y = LUCENT_SCATTER_GROUP) in;

layout(binding = LUCENT_TEX_VOXEL_SOURCE) uniform sampler2DArray shadowDepth;  // raw depth, no comparison
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_VISIBILITY, r32ui) uniform uimage3D voxelVisibility;
layout(std430, binding = LUCENT_SSBO_VOXEL_STATS) buffer VoxelStatsBlock { VoxelStats voxelStats; };

layout(location = LUCENT_LOC_SCATTER_LAYER) uniform int shadowLayer;
layout(location = LUCENT_LOC_SCATTER_LIGHT_BIT) uniform uint lightBit;

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = textureSize(shadowDepth, 0).xy;
  if (texel.x >= size.x || texel.y >= size.y) return;
  float depth = texelFetch(shadowDepth, ivec3(texel, shadowLayer), 0).r;
  if (depth <= 0.0) return;  // cleared: the light saw nothing here
  vec2 ndc = (vec2(texel) + 0.5) / vec2(size) * 2.0 - 1.0;
  mat4 clipToWorld = inverse(shadowViews[shadowLayer].viewProjection);
  vec4 world = clipToWorld * vec4(ndc, depth, 1.0);
  vec4 nearPoint = clipToWorld * vec4(ndc, 1.0, 1.0);  // reversed depth: 1 is the near plane
  vec3 surface = world.xyz / world.w;
  vec3 towardLight = normalize(nearPoint.xyz / nearPoint.w - surface);
  vec3 p = worldToVoxel(surface);
  // The stored depth sits a little behind the surface (polygon offset); check the voxel there and the one half a
  // voxel nearer the light, and mark the first occupied one.
  int resolution = voxelResolution();
  for (int i = 0; i < 2; ++i) {
    ivec3 v = ivec3(floor(p + towardLight * 0.5 * float(i)));
    if (any(lessThan(v, ivec3(0))) || any(greaterThanEqual(v, ivec3(resolution)))) continue;
    ivec3 at = voxelAddress(v);
    if (voxelOccupied(imageLoad(voxelAlbedo, at).r)) {
      imageAtomicOr(voxelVisibility, at, 1u << lightBit);
      return;
    }
  }
}
