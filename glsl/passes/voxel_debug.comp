#version 450 core
// Debug views of the voxel volumes, ray-marched from the camera: albedo, normal and emission show the first occupied
// voxel a pixel's ray meets; radiance composites the chosen volume (isotropic base, or one directional volume at the
// chosen mip level) front to back along the ray. Replaces the HDR image.
#include "lib/common.glsl"
#include "lib/voxel_bricks.glsl"
#include "lib/voxel_directional.glsl"

layout(local_size_x = LUCENT_CONE_GROUP, local_size_y = LUCENT_CONE_GROUP) in;

layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform readonly uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform readonly uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_EMISSION, r32ui) uniform readonly uimage3D voxelEmission;
layout(binding = LUCENT_TEX_VOXEL_RADIANCE) uniform sampler3D voxelRadianceTexture;
layout(binding = LUCENT_IMG_VOXEL_DEBUG_OUT, rgba16f) uniform writeonly image2D hdrImage;

vec4 sampleRadiance(vec3 uvw, uint direction, float level) {
  if (direction == 0u) return sampleTracedRadiance(voxelRadianceTexture, uvw);
  return sampleDirectionalVolume(int(direction) - 1, uvw, level);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(frame.viewport.x) || pixel.y >= int(frame.viewport.y)) return;
  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 nearPoint = frame.inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec4 farPoint = frame.inverseViewProjection * vec4(ndc, 0.5, 1.0);
  vec3 origin = nearPoint.xyz / nearPoint.w;
  vec3 direction = normalize(farPoint.xyz / farPoint.w - origin);
  // Clip the ray to the volume's box.
  vec3 lo = voxel.volumeMin.xyz, hi = lo + voxel.volume.z;
  vec3 safe = mix(direction, vec3(1e-12), lessThan(abs(direction), vec3(1e-12)));
  vec3 inverse = 1.0 / safe;
  vec3 t0 = (lo - origin) * inverse, t1 = (hi - origin) * inverse;
  float tNear = max(max(min(t0.x, t1.x), min(t0.y, t1.y)), max(min(t0.z, t1.z), 0.0));
  float tFar = min(min(max(t0.x, t1.x), max(t0.y, t1.y)), max(t0.z, t1.z));
  uint view = frame.counts.y;
  float level = float(voxel.toggles.z);
  uint radianceDirection = voxel.toggles.w;
  float step = voxelSize() * 0.5 * (radianceDirection == 0u ? 1.0 : exp2(level + 1.0));
  vec4 result = vec4(0.0);
  int resolution = voxelResolution();
  for (float t = tNear; t < tFar && result.a < 0.999; t += step) {
    vec3 p = origin + direction * t;
    if (view == LUCENT_VIEW_VOXEL_RADIANCE) {
      vec4 s = sampleRadiance(worldToVolumeUvw(p), radianceDirection, level);
      result += (1.0 - result.a) * s;
      continue;
    }
    ivec3 v = clamp(ivec3(floor(worldToVoxel(p))), ivec3(0), ivec3(resolution - 1));
    ivec3 at = voxelAddress(v);
    uint albedo = imageLoad(voxelAlbedo, at).r;
    if (!voxelOccupied(albedo)) continue;
    if (view == LUCENT_VIEW_VOXEL_ALBEDO) result = vec4(voxelColor(albedo), 1.0);
    else if (view == LUCENT_VIEW_VOXEL_NORMAL) result = vec4(voxelColor(imageLoad(voxelNormal, at).r), 1.0);
    else result = vec4(voxelColor(imageLoad(voxelEmission, at).r) * voxel.emission.x * float(voxel.modes.z), 1.0);
    break;
  }
  imageStore(hdrImage, pixel, vec4(result.rgb, 1.0));
}
