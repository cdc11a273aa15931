#version 450 core
// Light bouncing in the volume: every occupied voxel of this dispatch's class gathers the diffuse cone set around
// its normal through the directional mipmaps (lib/cone_trace.glsl: gatherDiffuse) and reflects it: its bounce light
// B = albedo x irradiance / pi, kept per voxel (R11F_G11F_B10F). The radiance volume holds direct light + emission +
// B; a gather replaces the voxel's old B by the new one in place (radiance += B_new - B_old), so it stays that sum
// after any number of gathers, and injection rebuilds it from the stored B (voxel.feedback). Repeated gathers
// through mipmaps that hold the last B converge to the light of every bounce (voxel_bounce.h). Two-sided voxels
// (opposite faces averaged away) have no hemisphere and keep no bounce light. With stats on, each work group adds
// its voxels' luminance change and new bounce light to a slot of the convergence statistics.
#include "lib/common.glsl"
#include "lib/cone_trace.glsl"
#include "lib/voxel_each.glsl"

layout(local_size_x = LUCENT_VOXEL_GROUP, local_size_y = LUCENT_VOXEL_GROUP, local_size_z = LUCENT_VOXEL_GROUP) in;

layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform readonly uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_RADIANCE, rgba16f) uniform image3D voxelRadiance;
layout(binding = LUCENT_IMG_VOXEL_BOUNCE, r11f_g11f_b10f) uniform image3D voxelBounce;
layout(std430, binding = LUCENT_SSBO_BOUNCE_STATS) buffer BounceStats { uint bounceStats[2 * LUCENT_BOUNCE_STAT_SLOTS]; };
layout(location = LUCENT_LOC_BOUNCE_SUBSET) uniform uvec4 subset;

shared float groupChange[LUCENT_VOXEL_GROUP * LUCENT_VOXEL_GROUP * LUCENT_VOXEL_GROUP];
shared float groupTotal[LUCENT_VOXEL_GROUP * LUCENT_VOXEL_GROUP * LUCENT_VOXEL_GROUP];

// The voxel's class among eight: a linear map of its coordinates' low bits, so a stagger of 2 is a checkerboard and
// of 4 or 8 every 2x2x2 block holds every class equally.
uint voxelClass(ivec3 v) { return uint((v.x + v.y + v.z) & 1) | (uint((v.y + v.z) & 1) << 1) | (uint(v.z & 1) << 2); }

void addFloat(uint index, float value) {
  uint old = bounceStats[index];
  for (int i = 0; i < 64; ++i) {
    uint seen = atomicCompSwap(bounceStats[index], old, floatBitsToUint(uintBitsToFloat(old) + value));
    if (seen == old) break;
    old = seen;
  }
}

void main() {
  ivec3 v = voxelOfInvocation();
  float change = 0.0, total = 0.0;
  bool inside = v.x >= 0;
  if (inside && (voxelClass(v) & subset.x) == subset.y) {
    ivec3 at = voxelAddress(v);
    uint albedoBits = imageLoad(voxelAlbedo, at).r;
    vec3 n = voxelColor(imageLoad(voxelNormal, at).r) * 2.0 - 1.0;
    if (voxelOccupied(albedoBits) && length(n) >= 0.25) {
      vec3 N = normalize(n);
      vec3 bounce = voxelColor(albedoBits) * gatherDiffuse(voxelCenterWorld(v), N).rgb;
      vec3 old = subset.z != 0u ? vec3(0.0) : imageLoad(voxelBounce, at).rgb;
      bounce = min(bounce, vec3(65000.0));
      imageStore(voxelBounce, at, vec4(bounce, 0.0));
      // What was stored, rounded to the bounce volume's precision, is what injection will add back: the radiance
      // swaps exactly that (swapping the unrounded value leaves a different rounding error in it every gather, and
      // the feedback then never settles).
      vec3 stored = imageLoad(voxelBounce, at).rgb;
      vec4 radiance = imageLoad(voxelRadiance, at);
      radiance.rgb = clamp(radiance.rgb + stored - old, vec3(0.0), vec3(65504.0));
      imageStore(voxelRadiance, at, radiance);
      const vec3 luma = vec3(0.2126, 0.7152, 0.0722);
      change = abs(dot(stored - old, luma));
      total = dot(stored, luma);
    }
  }
  if (subset.w == 0u) return;
  uint t = gl_LocalInvocationIndex;
  groupChange[t] = change;
  groupTotal[t] = total;
  barrier();
  for (uint stride = gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z / 2u; stride > 0u; stride /= 2u) {
    if (t < stride) groupChange[t] += groupChange[t + stride], groupTotal[t] += groupTotal[t + stride];
    barrier();
  }
  if (t == 0u && (groupChange[0] > 0.0 || groupTotal[0] > 0.0)) {
    uint group = gl_WorkGroupID.x + gl_NumWorkGroups.x * (gl_WorkGroupID.y + gl_NumWorkGroups.y * gl_WorkGroupID.z);
    uint slot = group % uint(LUCENT_BOUNCE_STAT_SLOTS);
    addFloat(2u * slot, groupChange[0]);
    addFloat(2u * slot + 1u, groupTotal[0]);
  }
}
