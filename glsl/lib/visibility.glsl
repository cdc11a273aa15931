// The visibility buffer's texel (render.gbuffer = visibility): the pixel's draw index + 1 (0: nothing drawn) and its
// triangle within the draw. Packed into one R32UI word, (draw + 1) << primitiveBits | triangle, when the scene's
// draws and largest draw fit in 32 bits (the renderer picks primitiveBits, LUCENT_LOC_VISIBILITY_BITS); else RG32UI
// with the two in x and y (primitiveBits 0).
#pragma once

layout(location = LUCENT_LOC_VISIBILITY_BITS) uniform uint primitiveBits;

uvec2 encodeVisibility(uint drawIndex, uint primitive) {
  return primitiveBits > 0u ? uvec2(((drawIndex + 1u) << primitiveBits) | primitive, 0u)
                            : uvec2(drawIndex + 1u, primitive);
}

// x the draw index + 1, y the triangle.
uvec2 decodeVisibility(uvec2 texel) {
  return primitiveBits > 0u ? uvec2(texel.x >> primitiveBits, texel.x & ((1u << primitiveBits) - 1u)) : texel;
}
