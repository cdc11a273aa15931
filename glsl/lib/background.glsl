// What a pixel without a surface shows: the environment map along the pixel's view ray, else render.background.
#pragma once

#include "lib/common.glsl"
#include "lib/environment.glsl"

// windowPoint: the pixel's centre in window coordinates (gl_FragCoord.xy, or pixel + 0.5).
vec3 backgroundRadiance(vec2 windowPoint) {
  if (frame.background.w == 0.0) return frame.background.rgb;
  vec2 ndc = windowPoint * frame.viewport.zw * 2.0 - 1.0;
  vec3 d;
  if (frame.cameraPosition.w > 0.0) {
    d = frame.cameraPosition.xyz;  // orthographic: every ray looks along the view direction
  } else {
    vec4 world = frame.inverseViewProjection * vec4(ndc, 0.5, 1.0);  // a point on the ray (reversed depth in (0, 1])
    d = world.xyz / world.w - frame.cameraPosition.xyz;
  }
  return environmentRadiance(normalize(d), 0.0);
}
