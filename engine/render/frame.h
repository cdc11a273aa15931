// What one frame's passes share: settings, the scene on the GPU, render targets, shadow maps, timers. The frame is
// an ordered list of passes (renderer.cpp); each pass reads and writes only what is named here.
#pragma once

#include <string>
#include <vector>

#include "gl/resources.h"
#include "gl/timer.h"
#include "glsl/shared/types.h"
#include "render/gpu_scene.h"
#include "render/settings.h"
#include "voxel/voxel_volume.h"

namespace lucent {

// Screen-sized targets, reallocated when the viewport changes.
struct FrameTargets {
  int width = 0, height = 0;
  gl::Texture albedo, normal, emissive, depth;  // the G-buffer (gbuffer_pass.h documents the formats)
  gl::Texture hdr;                              // RGBA16F linear radiance
  gl::Texture ldr;                              // RGBA8 display-referred, sRGB-encoded
  gl::Texture indirectDiffuse;                  // RGBA16F cone-traced irradiance / pi, AO in alpha (GI only)
  gl::Texture indirectSpecular;                 // RGBA16F cone-traced specular radiance (GI only)
  // cone.downsample > 1: what the cones traced, one texel per block: diffuse as above, specular rgb with the traced
  // pixel's index in its block in alpha (cone_upsample_pass.h)
  gl::Texture coneDiffuse, coneSpecular;
  gl::Framebuffer gbufferFramebuffer;           // deferred shading only
  // render.gbuffer = visibility: per pixel the draw index + 1 and the primitive (RG32UI, with `depth`), per material
  // the 8x8 tiles that show it (MaterialBinPass) and an RGBA8 view of `albedo` the resolve stores into.
  gl::Texture visibility, albedoStorage;
  unsigned visibilityPrimitiveBits = 0;  // the triangle's bits in a packed R32UI texel; 0: RG32UI (lib/visibility.glsl)
  gl::Framebuffer visibilityFramebuffer;
  gl::Buffer materialBins, materialTiles;
  // render.rasterizer = compute (and packed ids): `depth` is R32F (the compute rasterizer's resolve stores it), there
  // is no visibility or G-buffer framebuffer, and the compute rasterizer's lists (RasterCounters per batch and pass,
  // RasterTriangle per listed triangle, (triangle, tile) pairs) have room for rasterTriangleCapacity and
  // rasterTileCapacity entries.
  // rasterPixels: per pixel, depth bits << 32 | id (rasterInt64: one pass with 64-bit atomics), else the depth words
  // of every pixel followed by their ids.
  bool computeRaster = false, rasterInt64 = false;
  gl::Buffer rasterCounters, rasterTriangles, rasterTiles, rasterPixels;
  gl::Buffer rasterClipped;  // triangles to clip: room for every triangle of the scene (rasterClipCapacity)
  uint32_t rasterTriangleCapacity = 0, rasterTileCapacity = 0, rasterClipCapacity = 0;
  // Forward shading: with MSAA, multisampled RGBA16F radiance and float depth resolved into `hdr`; without, the
  // forward framebuffer draws into `hdr` and `depth` directly.
  gl::Texture msaaColor, msaaDepth;
  int samples = 1;  // samples per pixel the forward targets really have (render.msaa, within the driver's limits)
  gl::Framebuffer forwardFramebuffer, resolveFramebuffer;
  // Forward shading with GI: the opaque surfaces' normal (as `normal`), depth and fragment depth (R32F) at one
  // sample per pixel (ConeGBufferPass); the cone-tracing passes read the first two as deferred shading's G-buffer.
  gl::Texture coneNormal, coneDepth, coneFragmentDepth;
  gl::Framebuffer coneFramebuffer;
  const gl::Texture& coneInputNormal() const { return coneNormal ? coneNormal : normal; }
  const gl::Texture& coneInputDepth() const { return coneDepth ? coneDepth : depth; }
  // The depth the depth pre-pass wrote (multisampled with MSAA): what light culling reads.
  const gl::Texture& sceneDepth() const { return msaaDepth ? msaaDepth : depth; }
};

// Depth layers for shadowed lights: one per directional or spot light, six (a cube) per point light; allocated only
// when the scene has shadowed lights.
struct ShadowMaps {
  int resolution = 0;
  std::vector<gpu::GpuShadowView> views;  // one per layer
  std::vector<int> layersPerLight;        // for each shadowed light in light order: 1, or 6 for a point light
  gl::Buffer viewBuffer;
  gl::Texture depth;  // GL_TEXTURE_2D_ARRAY, DEPTH_COMPONENT32F, reversed depth
  gl::Framebuffer framebuffer;
  gl::Sampler compareSampler;  // GL_GEQUAL comparison, bilinear (hardware 2x2 PCF per tap)
  bool valid = false;          // false: must be re-rendered (lights or shadow settings changed)
};

struct Frame {
  const Settings& settings;
  const GpuScene& scene;
  gl::GpuTimers& timers;
  FrameTargets& targets;
  ShadowMaps& shadows;
  const gpu::FrameUniforms& uniforms;
  VoxelVolume* voxels;  // null when voxel GI is off
  class LightGrid* grid;  // null unless shading reads per-tile or per-cluster lists (lighting/light_grid.h)
  // Lights with a finite range (point and spot lights with range > 0): the only ones culling can reject.
  uint32_t boundedLights = 0;
};

// How this frame's camera passes draw the scene (GpuScene::drawFromCamera): the camera's view volume and position,
// render.frustumCulling and render.frontToBack.
inline CameraDraw cameraDraw(const Frame& frame, GLint triangleOffsetLocation = -1) {
  CameraDraw view;
  view.viewProjection = frame.uniforms.viewProjection;
  view.cameraPosition = frame.uniforms.cameraPosition;
  view.frustumCulling = frame.settings.render.frustumCulling;
  view.frontToBack = frame.settings.render.frontToBack;
  view.triangleOffsetLocation = triangleOffsetLocation;
  return view;
}

class Pass {
 public:
  virtual ~Pass() = default;
  virtual const char* name() const = 0;
  virtual bool shouldRun(const Frame&) const { return true; }
  virtual void execute(Frame& frame) = 0;
};

}  // namespace lucent
