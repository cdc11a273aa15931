// The screen targets several passes share, in one place: their formats and sizes as functions of the frame, and the
// framebuffers that draw into them. Passes that create the same target create it with these descriptions.
//   hdr                 RGBA16F                linear radiance
//   ldr                 RGBA8                  tone-mapped, sRGB-encoded
//   G-buffer            20 B per pixel (41.5 MB at 1920x1080):
//     albedo            GL_SRGB8_ALPHA8        4 B  base colour (sRGB storage), a = occlusion
//     normal            GL_RGBA16              8 B  octahedral normal (2 x 16 bit), roughness, metallic
//     emissive          GL_R11F_G11F_B10F      4 B  emitted radiance (max 65000 per channel)
//     depth             GL_DEPTH_COMPONENT32F  4 B  reversed depth (R32F when the compute rasterizer stores it)
//   forward with MSAA   multisampled RGBA16F radiance and 32-bit depth, resolved into hdr
#pragma once

#include "passes/pass.h"

namespace lucent {

// How the visibility buffer stores a pixel's draw and triangle, and what draws it (visibility.h,
// visibility_raster.h).
struct VisibilityLayout {
  unsigned primitiveBits = 0;  // the triangle's bits in a packed R32UI texel; 0: RG32UI (lib/visibility.glsl)
  bool computeRaster = false;  // the compute rasterizer draws it (needs packed ids)
  bool rasterInt64 = false;    // ... in one pass with 64-bit atomics
};
VisibilityLayout visibilityLayout(const Frame& frame);

ResourceDesc hdrDesc(const Frame& frame);
ResourceDesc depthDesc(const Frame& frame);           // the depth the camera passes test and the cone passes read
ResourceDesc gbufferDesc(const Frame& frame, Res r);  // albedo, normal or emissive
ResourceDesc forwardColorDesc(const Frame& frame);    // forward shading with MSAA (frame.msaaSamples > 1)
ResourceDesc forwardDepthDesc(const Frame& frame);

bool forwardMsaa(const Frame& frame);  // forward shading into multisampled targets
// The samples per pixel forward shading's targets really have (the driver may give more than asked); 1 without MSAA.
int forwardSamples(const Frame& frame);
// The framebuffers: the G-buffer's three targets and depth (depth pre-pass, G-buffer), forward shading's radiance
// and depth (depth pre-pass, forward shading).
std::vector<std::pair<GLenum, Res>> gbufferAttachments();
std::vector<std::pair<GLenum, Res>> forwardAttachments(const Frame& frame);
// The depth the light grid bounds its cells by: the pre-pass's (multisampled with MSAA).
Res sceneDepth(const Frame& frame);
// What the cone-tracing passes read as normal and depth: the G-buffer's (deferred), or the cone g-buffer's
// (forward shading, cone_gbuffer.h).
Res coneInputNormal(const Frame& frame);
Res coneInputDepth(const Frame& frame);
// Binds the cone-traced indirect light (black when no cones are traced) for the shading passes.
void bindIndirectLight(const Frame& frame);

}  // namespace lucent
