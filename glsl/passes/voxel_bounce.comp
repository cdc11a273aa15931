#version 450 core
// Second bounce (optional, voxel.bounces = 2): every occupied voxel cone-traces the diffuse cone set around its
// normal through the first-bounce mipmaps and adds the light it reflects (albedo / pi x irradiance) to its own
// radiance; the mipmaps are then rebuilt from the result. Emission and direct light stay as injected.
#include "lib/common.glsl"
#include "lib/cone_trace.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform readonly uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_RADIANCE, rgba16f) uniform image3D voxelRadiance;

void main() {
  ivec3 v = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(v, ivec3(voxelResolution())))) return;
  uint albedoBits = imageLoad(voxelAlbedo, v).r;
  if (!voxelOccupied(albedoBits)) return;
  vec3 n = voxelColor(imageLoad(voxelNormal, v).r) * 2.0 - 1.0;
  if (length(n) < 0.25) return;  // two-sided voxel: no hemisphere to integrate over
  vec3 N = normalize(n);
  vec3 T = normalize(abs(N.x) < 0.9 ? cross(N, vec3(1, 0, 0)) : cross(N, vec3(0, 1, 0)));
  vec3 B = cross(N, T);
  vec3 apex = voxelCenterWorld(v) + N * voxel.cone.x * voxelSize();
  vec3 irradiance = vec3(0.0);
  uint count = uint(voxel.coneShape.z);
  for (uint i = 0u; i < count; ++i) {
    vec4 cone = voxel.coneDirections[i];
    vec3 direction = normalize(T * cone.x + B * cone.y + N * cone.z);
    irradiance += cone.w * traceCone(apex, direction, voxel.coneShape.x, voxel.cone.z, N, voxel.sky.w).rgb;
  }
  vec4 radiance = imageLoad(voxelRadiance, v);
  radiance.rgb += voxelColor(albedoBits) / PI * irradiance;
  imageStore(voxelRadiance, v, vec4(min(radiance.rgb, vec3(65504.0)), radiance.a));
}
