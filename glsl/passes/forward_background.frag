#version 450 core
// Forward shading's background: the environment map along each pixel's view ray (lib/background.glsl), as deferred
// lighting shows it.
#include "lib/background.glsl"

layout(location = LUCENT_OUT_COLOR) out vec4 outColor;

void main() { outColor = vec4(backgroundRadiance(gl_FragCoord.xy), 1.0); }
