#version 450 core
// Voxelization, fragment stage: the material's albedo, normal and emission at this fragment, averaged into every
// voxel of the pixel column that the triangle touches (one voxel when conservative voxelization is off).
#include "lib/common.glsl"
#include "lib/voxel_atomics.glsl"
#include "lib/voxel_coverage.glsl"

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = LUCENT_TEX_EMISSIVE) uniform sampler2D emissiveTexture;
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform coherent volatile uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform coherent volatile uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_EMISSION, r32ui) uniform coherent volatile uimage3D voxelEmission;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_VOXEL_REGION_MIN) uniform ivec3 regionMin;
layout(location = LUCENT_LOC_VOXEL_REGION_MAX) uniform ivec3 regionMax;

in GeometryOut {
  vec3 normal;
  vec4 texcoord;
  vec4 oneMinusColor;
  float depth;
  flat vec4 boundsXY;
  flat vec3 depthRange;
  flat int axis;
  flat vec3 corner0;
  flat vec3 corner1;
  flat vec3 corner2;
} fin;

LUCENT_DEFINE_VOXEL_AVERAGE(averageEmission, mergeEmission, voxelEmission)
LUCENT_DEFINE_VOXEL_AVERAGE_PAIR(mergeAlbedoNormal, voxelAlbedo, voxelNormal)

void main() {
  vec2 pixel = gl_FragCoord.xy;
  bool conservative = voxel.modes.x != LUCENT_CONSERVATIVE_OFF;
  if (voxel.modes.x == LUCENT_CONSERVATIVE_GEOMETRY_SHADER &&
      (any(lessThan(pixel, fin.boundsXY.xy)) || any(greaterThan(pixel, fin.boundsXY.zw))))
    discard;

  GpuMaterial material = materials[draws[drawIndex].indices.x];
  vec4 baseColor = (1.0 - fin.oneMinusColor) * material.baseColorFactor * texture(baseColorTexture, materialUv(material, LUCENT_TEX_BASE_COLOR, fin.texcoord));
  if (material.flags.x == LUCENT_ALPHA_MASK && baseColor.a < material.emissive.w) discard;
  vec3 N = normalize(fin.normal);
  vec3 emission = material.emissive.rgb * texture(emissiveTexture, materialUv(material, LUCENT_TEX_EMISSIVE, fin.texcoord)).rgb;

  // Depth layers the triangle reaches inside this pixel column: its plane's depth at the centre +- the change over
  // half a pixel, limited to the triangle's own depth extent.
  float lo = fin.depth, hi = fin.depth;
  if (conservative) {
    lo = max(fin.depthRange.x, fin.depth - fin.depthRange.z);
    hi = min(fin.depthRange.y, fin.depth + fin.depthRange.z);
  }
  int resolution = voxelResolution();
  int first = clamp(int(floor(lo)), 0, resolution - 1), last = clamp(int(floor(hi)), 0, resolution - 1);
  if (hi < 0.0 || lo >= float(resolution)) discard;
  ivec2 column = ivec2(floor(pixel));
  bool exact = conservative && voxel.voxelization.x != 0u;
  for (int layer = first; layer <= last; ++layer) {
    if (exact && !triangleOverlapsVoxel(ivec3(column, layer), fin.corner0, fin.corner1, fin.corner2)) continue;
    ivec3 v = voxelUnswizzle(ivec3(column, layer), fin.axis);
    if (any(lessThan(v, regionMin)) || any(greaterThanEqual(v, regionMax))) continue;
    mergeAlbedoNormal(v, clamp(baseColor.rgb, 0.0, 1.0) * 255.0, clamp(N * 0.5 + 0.5, 0.0, 1.0) * 255.0, 1u);
    if (voxel.modes.z != 0u) averageEmission(v, emission / voxel.emission.x);
  }
}
