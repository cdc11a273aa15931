#version 450 core
// Tone mapping: exposure (2^EV), then a named operator (Khronos PBR Neutral, the ACES fit of Narkowicz 2015, or
// none), then the sRGB transfer function; writes the 8-bit display image. Debug views skip exposure and operator.
#include "lib/common.glsl"

layout(local_size_x = LUCENT_TONEMAP_GROUP, local_size_y = LUCENT_TONEMAP_GROUP) in;

layout(binding = LUCENT_TEX_HDR) uniform sampler2D hdrTexture;
layout(binding = LUCENT_IMG_LDR, rgba8) uniform writeonly image2D ldrImage;

// Khronos PBR Neutral tone mapper (Khronos 3D Commerce, 2024 specification).
vec3 khronosPbrNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

// Krzysztof Narkowicz's fit of the ACES filmic curve (2015).
vec3 acesFitted(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }

vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (pixel.x >= int(frame.viewport.x) || pixel.y >= int(frame.viewport.y)) return;
  vec3 color = max(texelFetch(hdrTexture, pixel, 0).rgb, vec3(0.0));
  if (frame.counts.y == LUCENT_VIEW_FINAL) {
    color *= frame.exposure.x;
    if (frame.counts.z == LUCENT_TONEMAP_KHRONOS_PBR_NEUTRAL) color = khronosPbrNeutral(color);
    else if (frame.counts.z == LUCENT_TONEMAP_ACES) color = acesFitted(color);
  }
  imageStore(ldrImage, pixel, vec4(linearToSrgb(color), 1.0));
}
