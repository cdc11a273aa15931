#version 450 core
// Upsampling of downsampled cone tracing (cone.downsample = d > 1): each pixel blends the traces of the four blocks
// nearest it (bilinear weights over the block centres) by how much their traced surfaces are like its own: view
// distance within a few percent, normals alike (a joint bilateral upsampling, Kopf et al. 2007). A pixel none of
// whose four traces is alike (a thin object, a silhouette) takes the most alike one. Sky pixels get zero, as in
// full-resolution tracing.
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "shared/voxel.h"

layout(local_size_x = LUCENT_CONE_GROUP, local_size_y = LUCENT_CONE_GROUP) in;

layout(binding = LUCENT_TEX_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_TEX_CONE_DIFFUSE) uniform sampler2D coneDiffuse;
layout(binding = LUCENT_TEX_CONE_SPECULAR) uniform sampler2D coneSpecular;  // rgb; a: traced pixel's index in block
layout(binding = LUCENT_IMG_INDIRECT_DIFFUSE, rgba16f) uniform writeonly image2D indirectDiffuse;
layout(binding = LUCENT_IMG_INDIRECT_SPECULAR, rgba16f) uniform writeonly image2D indirectSpecular;
layout(location = LUCENT_LOC_CONE_DOWNSAMPLE) uniform int downsample;

// View distance of the surface at `pixel` whose reversed depth is `depth` (perspective or orthographic).
float viewDistance(ivec2 pixel, float depth) {
  vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
  return -(frame.view * vec4(world.xyz / world.w, 1.0)).z;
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
  vec3 N = decodeOctahedral(texelFetch(gbufferNormal, pixel, 0).xy);
  float distance = viewDistance(pixel, depth);
  ivec2 low = textureSize(coneDiffuse, 0);
  vec2 position = (vec2(pixel) + 0.5) / float(downsample) - 0.5;  // in block units, block centres on integers
  ivec2 base = ivec2(floor(position));
  vec2 f = position - vec2(base);
  vec4 diffuse = vec4(0.0), bestDiffuse = vec4(0.0);
  vec3 specular = vec3(0.0), bestSpecular = vec3(0.0);
  float total = 0.0, best = -1.0;
  for (int i = 0; i < 4; ++i) {
    ivec2 offset = ivec2(i & 1, i >> 1);
    ivec2 block = clamp(base + offset, ivec2(0), low - 1);
    vec4 s = texelFetch(coneSpecular, block, 0);
    int chosen = int(s.a + 0.5);
    ivec2 traced = block * downsample + ivec2(chosen % downsample, chosen / downsample);
    float tracedDepth = texelFetch(gbufferDepth, traced, 0).r;
    if (tracedDepth <= 0.0) continue;  // a block of sky: nothing traced
    vec3 tracedN = decodeOctahedral(texelFetch(gbufferNormal, traced, 0).xy);
    float relative = abs(viewDistance(traced, tracedDepth) - distance) / max(distance, 1e-6);
    float alike = exp(-relative * 50.0) * pow(max(dot(N, tracedN), 0.0), 8.0);  // 1 alike .. 0 unrelated
    vec2 bilinear = mix(1.0 - f, f, vec2(offset));
    float w = bilinear.x * bilinear.y * alike;
    vec4 d = texelFetch(coneDiffuse, block, 0);
    diffuse += w * d;
    specular += w * s.rgb;
    total += w;
    if (alike > best) best = alike, bestDiffuse = d, bestSpecular = s.rgb;
  }
  if (total > 1e-4) {
    diffuse /= total;
    specular /= total;
  } else {
    diffuse = bestDiffuse;
    specular = bestSpecular;
  }
  imageStore(indirectDiffuse, pixel, diffuse);
  imageStore(indirectSpecular, pixel, vec4(specular, 1.0));
}
