#version 450 core
// Indirect light by voxel cone tracing, per G-buffer pixel (compute). Diffuse: a set of cones over the hemisphere
// around the normal whose weights integrate the cosine lobe (engine/voxel/cone_sets.cpp computes them; they sum to
// pi), giving irradiance / pi and, from their occlusion, ambient occlusion. Specular: one cone along the mirror
// direction whose aperture follows GGX roughness (see specularConeTan). Outputs feed the deferred lighting pass.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/cone_trace.glsl"

layout(local_size_x = LUCENT_CONE_GROUP, local_size_y = LUCENT_CONE_GROUP) in;

layout(binding = LUCENT_TEX_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_IMG_INDIRECT_DIFFUSE, rgba16f) uniform writeonly image2D indirectDiffuse;
layout(binding = LUCENT_IMG_INDIRECT_SPECULAR, rgba16f) uniform writeonly image2D indirectSpecular;

// Specular cone aperture from GGX roughness. GGX importance sampling (Walter et al. 2007) draws half-vector angles
// with tan(theta_h) = alpha * sqrt(xi / (1 - xi)), alpha = roughness^2; the median (xi = 1/2) is tan(theta_h) = alpha.
// Reflection doubles the angle between the half vector and the normal, so half the reflected lobe's directions lie
// within 2 atan(alpha) of the mirror direction: that is the cone's half-angle (times the user's aperture scale),
// kept below 60 degrees, where one cone stops being a useful model of the lobe.
float specularConeTan(float roughness) {
  float alpha = roughness * roughness;
  float halfAngle = min(2.0 * atan(alpha) * voxel.coneShape.y, 1.0472);
  return tan(halfAngle);
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  float depth = texelFetch(gbufferDepth, pixel, 0).r;
  if (depth <= 0.0) {
    imageStore(indirectDiffuse, pixel, vec4(0.0));
    imageStore(indirectSpecular, pixel, vec4(0.0));
    return;
  }
  vec4 normalRoughMetal = texelFetch(gbufferNormal, pixel, 0);
  vec3 N = decodeOctahedral(normalRoughMetal.xy);
  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  vec3 position = world.xyz / world.w;
  vec3 V = frame.cameraPosition.w > 0.0 ? -frame.cameraPosition.xyz : normalize(frame.cameraPosition.xyz - position);
  // Start a few voxels off the surface so a cone does not see the surface's own voxels.
  vec3 apex = position + N * voxel.cone.x * voxelSize();
  float maxDistance = voxel.cone.z;

  vec4 diffuse = vec4(0.0);
  if (voxel.toggles.x != 0u) {
    vec3 T = normalize(abs(N.x) < 0.9 ? cross(N, vec3(1, 0, 0)) : cross(N, vec3(0, 1, 0)));
    vec3 B = cross(N, T);
    float occlusion = 0.0;
    vec3 irradiance = vec3(0.0);
    uint count = uint(voxel.coneShape.z);
    for (uint i = 0u; i < count; ++i) {
      vec4 cone = voxel.coneDirections[i];
      vec3 direction = normalize(T * cone.x + B * cone.y + N * cone.z);
      vec4 traced = traceCone(apex, direction, voxel.coneShape.x, maxDistance, N, voxel.sky.w);
      irradiance += cone.w * traced.rgb;
      occlusion += cone.w * traced.a;
    }
    diffuse = vec4(irradiance / PI, occlusion / PI);  // weights sum to pi
  }
  vec3 specular = vec3(0.0);
  if (voxel.toggles.y != 0u) {
    vec3 R = reflect(-V, N);
    specular = traceCone(apex, R, specularConeTan(normalRoughMetal.z), maxDistance, N, voxel.sky.w).rgb;
  }
  imageStore(indirectDiffuse, pixel, min(diffuse, vec4(65504.0)));
  imageStore(indirectSpecular, pixel, vec4(min(specular, vec3(65504.0)), 1.0));
}
