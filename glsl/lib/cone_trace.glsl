// Cone tracing through the voxel radiance volumes (Crassin et al., "Interactive Indirect Illumination Using Voxel
// Cone Tracing", 2011). A cone marches from its apex; each sample's footprint matches the cone's diameter there:
// below one voxel it reads the isotropic full-resolution radiance, from one to two voxels it blends into the first
// directional level, beyond that it reads directional level log2(diameter / 2 voxels), where the +-X, +-Y, +-Z
// volumes the cone faces are blended by the squared components of its direction. Samples are composited front to
// back; opacity is corrected for the step length (a sample is a slab one diameter thick, the step is stepFactor
// diameters), and the march stops at the occlusion threshold, the maximum distance, or the volume's edge, where the
// unoccluded remainder sees the sky radiance.
#pragma once
#include "lib/voxel.glsl"

layout(binding = LUCENT_TEX_VOXEL_RADIANCE) uniform sampler3D voxelRadianceTexture;
layout(binding = LUCENT_TEX_VOXEL_DIRECTIONAL) uniform sampler3D voxelDirectional[6];

vec4 sampleDirectional(vec3 uvw, vec3 direction, float level) {
  vec3 w = direction * direction;
  vec4 x = direction.x >= 0.0 ? textureLod(voxelDirectional[0], uvw, level) : textureLod(voxelDirectional[1], uvw, level);
  vec4 y = direction.y >= 0.0 ? textureLod(voxelDirectional[2], uvw, level) : textureLod(voxelDirectional[3], uvw, level);
  vec4 z = direction.z >= 0.0 ? textureLod(voxelDirectional[4], uvw, level) : textureLod(voxelDirectional[5], uvw, level);
  return w.x * x + w.y * y + w.z * z;
}

// Radiance and opacity of the volume over a footprint `diameterVoxels` wide at `uvw`, seen along `direction`.
vec4 sampleVoxels(vec3 uvw, vec3 direction, float diameterVoxels) {
#ifdef LUCENT_CONE_SKIP_BASE
  // The second-bounce pass writes the base radiance volume while tracing: read only the directional mips.
  return sampleDirectional(uvw, direction, max(log2(diameterVoxels * 0.5), 0.0));
#endif
  if (diameterVoxels <= 1.0) return textureLod(voxelRadianceTexture, uvw, 0.0);
  if (diameterVoxels < 2.0)
    return mix(textureLod(voxelRadianceTexture, uvw, 0.0), sampleDirectional(uvw, direction, 0.0), diameterVoxels - 1.0);
  return sampleDirectional(uvw, direction, log2(diameterVoxels * 0.5));
}

// rgb: radiance arriving along the cone's axis at its apex, a: occlusion (0 = open, 1 = blocked).
// `surfaceNormal`/`lift`: a sample's footprint is a voxel-aligned cube one diameter wide, and trilinear filtering
// reaches a texel further; near a grazing cone's apex that box contains the surface the cone starts from, which
// then occludes its own cone (a flat open floor would report AO). Samples are raised along the normal until the
// filtered footprint clears the tangent plane: by lift * max(0, 1.5 diameter - height of the axis point).
vec4 traceCone(vec3 apex, vec3 direction, float tanHalfAngle, float maxDistance, vec3 surfaceNormal, float lift) {
  float size = voxelSize();
  float stepFactor = voxel.cone.y;
  float threshold = voxel.cone.w;
  vec3 color = vec3(0.0);
  float alpha = 0.0;
  float distance = size;  // the first sample is centred one voxel out, covering the apex's own voxel
  bool leftVolume = false;
  for (int i = 0; i < 512 && alpha < threshold; ++i) {
    if (distance > maxDistance) break;
    float diameter = max(2.0 * tanHalfAngle * distance, size);
    float height = distance * dot(direction, surfaceNormal);
    vec3 position = apex + direction * distance + surfaceNormal * (lift * max(0.0, 1.5 * diameter - height));
    vec3 uvw = worldToVolumeUvw(position);
    // A step that leaves the volume takes one last sample where the axis crosses the boundary, so coarse steps do
    // not jump over a wall that lies on the boundary (a closed room fitted by its own bounds).
    bool leaving = any(lessThan(uvw, vec3(0.0))) || any(greaterThan(uvw, vec3(1.0)));
    if (leaving) uvw = clamp(uvw, vec3(0.0), vec3(1.0));
    vec4 s = sampleVoxels(uvw, direction, diameter / size);
    if (s.a > 0.0) {
      // A sample stands for a slab one diameter thick; the step covers stepFactor of that.
      float corrected = 1.0 - pow(max(1.0 - s.a, 0.0), stepFactor);
      s.rgb *= corrected / s.a;
      s.a = corrected;
      color += (1.0 - alpha) * s.rgb;
      alpha += (1.0 - alpha) * s.a;
    }
    if (leaving) {
      leftVolume = true;
      break;
    }
    distance += stepFactor * diameter;
  }
  if (leftVolume) color += (1.0 - alpha) * voxel.sky.rgb;
  return vec4(color, alpha);
}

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

// The apex of a surface's cones: a few voxels off the surface, so a cone does not see the surface's own voxels.
vec3 coneApex(vec3 position, vec3 N) { return position + N * voxel.cone.x * voxelSize(); }

// Diffuse: the cone set over the hemisphere around N, whose weights integrate the cosine lobe (they sum to pi).
// rgb: irradiance / pi, a: ambient occlusion. Zero when diffuse cones are off.
vec4 traceDiffuseCones(vec3 position, vec3 N) {
  if (voxel.toggles.x == 0u) return vec4(0.0);
  vec3 apex = coneApex(position, N);
  vec3 T = normalize(abs(N.x) < 0.9 ? cross(N, vec3(1, 0, 0)) : cross(N, vec3(0, 1, 0)));
  vec3 B = cross(N, T);
  float occlusion = 0.0;
  vec3 irradiance = vec3(0.0);
  uint count = uint(voxel.coneShape.z);
  for (uint i = 0u; i < count; ++i) {
    vec4 cone = voxel.coneDirections[i];
    vec3 direction = normalize(T * cone.x + B * cone.y + N * cone.z);
    vec4 traced = traceCone(apex, direction, voxel.coneShape.x, voxel.cone.z, N, voxel.sky.w);
    irradiance += cone.w * traced.rgb;
    occlusion += cone.w * traced.a;
  }
  return vec4(irradiance / PI, occlusion / PI);
}

// Specular: one cone along the mirror direction. Zero when specular cones are off.
vec3 traceSpecularCone(vec3 position, vec3 N, vec3 V, float roughness) {
  if (voxel.toggles.y == 0u) return vec3(0.0);
  return traceCone(coneApex(position, N), reflect(-V, N), specularConeTan(roughness), voxel.cone.z, N, voxel.sky.w).rgb;
}
