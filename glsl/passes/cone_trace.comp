#version 450 core
// Indirect light by voxel cone tracing, per G-buffer pixel (compute). Diffuse: a set of cones over the hemisphere
// around the normal whose weights integrate the cosine lobe (engine/voxel/cone_sets.cpp computes them; they sum to
// pi), giving irradiance / pi and, from their occlusion, ambient occlusion. Specular: one cone along the mirror
// direction whose aperture follows GGX roughness (see specularConeTan in lib/cone_trace.glsl). Outputs feed the deferred lighting pass,
// or, with cone.downsample = d > 1, one trace per d x d block (its nearest surface) feeds cone_upsample.comp.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/cone_trace.glsl"

layout(local_size_x = LUCENT_CONE_GROUP, local_size_y = LUCENT_CONE_GROUP) in;

layout(binding = LUCENT_TEX_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_IMG_INDIRECT_DIFFUSE, rgba16f) uniform writeonly image2D indirectDiffuse;
layout(binding = LUCENT_IMG_INDIRECT_SPECULAR, rgba16f) uniform writeonly image2D indirectSpecular;

layout(location = LUCENT_LOC_CONE_DOWNSAMPLE) uniform int downsample;  // 1: every pixel; d: one pixel of each d x d

void main() {
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  if (texel.x * downsample >= size.x || texel.y * downsample >= size.y) return;
  // Downsampled: trace the block's nearest surface (largest reversed depth), and say which pixel that was. A pixel
  // must be nearer by more than a relative 1e-5 to displace an earlier one: on a surface facing the camera the
  // block's depths differ only by rounding, and the choice (so the image) must not flip with a depth's last bits
  // (the hardware and compute rasterizers interpolate depth within a few ulps of each other, not bit for bit).
  ivec2 pixel = texel * downsample;
  float depth = texelFetch(gbufferDepth, pixel, 0).r;
  int chosen = 0;
  for (int i = 1; i < downsample * downsample; ++i) {
    ivec2 p = texel * downsample + ivec2(i % downsample, i / downsample);
    if (p.x >= size.x || p.y >= size.y) continue;
    float d = texelFetch(gbufferDepth, p, 0).r;
    if (d > depth * (1.0 + 1e-5)) depth = d, pixel = p, chosen = i;
  }
  if (depth <= 0.0) {
    imageStore(indirectDiffuse, texel, vec4(0.0));
    imageStore(indirectSpecular, texel, vec4(0.0));
    return;
  }
  vec4 normalRoughMetal = texelFetch(gbufferNormal, pixel, 0);
  vec3 N = decodeOctahedral(normalRoughMetal.xy);
  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  vec3 position = world.xyz / world.w;
  vec3 V = frame.cameraPosition.w > 0.0 ? -frame.cameraPosition.xyz : normalize(frame.cameraPosition.xyz - position);
  vec4 diffuse = traceDiffuseCones(position, N);
  vec3 specular = traceSpecularCone(position, N, V, normalRoughMetal.z);
  imageStore(indirectDiffuse, texel, min(diffuse, vec4(65504.0)));
  imageStore(indirectSpecular, texel, vec4(min(specular, vec3(65504.0)), downsample > 1 ? float(chosen) : 1.0));
}
