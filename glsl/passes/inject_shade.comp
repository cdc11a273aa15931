#version 450 core
// Radiance injection, shading: for every occupied voxel, diffuse (Lambert) radiance from each light, times the
// light's visibility, plus the voxel's emission. Visibility comes from the scatter pass's bits (method a) or, for
// method (b), from looking the voxel up in the light's shadow map (directional, spot and point cube maps). With
// voxel.feedback it adds the voxel's stored bounce light (voxel_bounce.comp), which the gathers keep up to date.
// Output: RGBA16F radiance (rgb, premultiplied by opacity) and opacity (a) at full resolution.
#include "lib/common.glsl"
#include "lib/voxel_each.glsl"
#include "lib/lights.glsl"
#include "lib/shadows.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform readonly uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_EMISSION, r32ui) uniform readonly uimage3D voxelEmission;
layout(binding = LUCENT_IMG_VOXEL_VISIBILITY, r32ui) uniform readonly uimage3D voxelVisibility;
layout(binding = LUCENT_IMG_VOXEL_RADIANCE, rgba16f) uniform writeonly image3D voxelRadiance;
layout(binding = LUCENT_IMG_VOXEL_BOUNCE, r11f_g11f_b10f) uniform readonly image3D voxelBounce;

void main() {
  ivec3 v = voxelOfInvocation();
  if (v.x < 0) return;
  ivec3 at = voxelAddress(v);
  uint albedoPacked = imageLoad(voxelAlbedo, at).r;
  if (!voxelOccupied(albedoPacked)) {
    imageStore(voxelRadiance, at, vec4(0.0));
    return;
  }
  vec3 albedo = voxelColor(albedoPacked);
  vec3 n = voxelColor(imageLoad(voxelNormal, at).r) * 2.0 - 1.0;
  float nLength = length(n);
  // Opposite faces averaged into one voxel cancel: such a voxel is lit from both sides.
  bool twoSided = nLength < 0.25;
  vec3 N = twoSided ? vec3(0.0) : n / nLength;
  vec3 position = voxelCenterWorld(v);
  uint visibility = voxel.modes.y == LUCENT_INJECT_SCATTER ? imageLoad(voxelVisibility, at).r : 0u;

  vec3 radiance = vec3(0.0);
  uint shadowedIndex = 0u;
  for (uint i = 0u; i < voxel.modes.w; ++i) {
    GpuLight light = lights[i];
    LightSample s = sampleLight(light, position);
    float cosine = twoSided ? 1.0 : dot(N, s.L);
    bool shadowed = light.spotShadow.z >= 0.0;
    float visible = 1.0;
    if (shadowed) {
      if (voxel.modes.y == LUCENT_INJECT_SCATTER)
        visible = shadowedIndex < LUCENT_VOXEL_MAX_SCATTER_LIGHTS && (visibility & (1u << shadowedIndex)) != 0u ? 1.0 : 0.0;
      else
        // Test a point one voxel toward the light from the voxel centre: the centre itself lies inside the
        // surface's voxel and would shadow itself.
        visible = shadowFactor(light, position + s.L * voxelSize(), twoSided ? vec3(0.0) : N, s.distance, 1.0, 0.0,
                               frame.shadow.z);
      ++shadowedIndex;
    }
    if (cosine > 0.0) radiance += albedo / PI * s.irradiance * cosine * visible;
  }
  if (voxel.modes.z != 0u) radiance += voxelColor(imageLoad(voxelEmission, at).r) * voxel.emission.x;
  if (voxel.voxelization.y != 0u) radiance += imageLoad(voxelBounce, at).rgb;
  imageStore(voxelRadiance, at, vec4(min(radiance, vec3(65504.0)), 1.0));
}
