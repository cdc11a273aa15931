// The renderer: owns the scene's GPU data, the frame's targets and the ordered pass list
//   shadow maps -> voxelize -> inject -> voxel mips -> visibility buffer -> material bins -> g-buffer resolve
//   (deferred; render.gbuffer = raster: depth pre-pass -> g-buffer; forward: depth pre-pass) -> light grid cells ->
//   light assignment (light grid) -> cone tracing (deferred) -> deferred lighting | forward shading ->
//   voxel debug view -> tone map
// and runs it once per render() call; each pass decides from the settings whether it runs. Needs a current OpenGL
// 4.5 context.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame.h"
#include "scene/image_io.h"

namespace lucent {

struct MemoryEntry {
  std::string resource;
  size_t bytes;
};

class Renderer {
 public:
  Renderer(const Scene& scene, const Settings& settings);
  ~Renderer();

  void setSettings(const Settings& settings);  // marks shadow maps for re-rendering when their settings change
  const Settings& settings() const { return settings_; }
  void render(const CameraView& camera, int width, int height);

  ImageRGBA32F readHdr() const;  // linear radiance, row 0 at the top
  ImageRGBA8 readLdr() const;    // tone-mapped sRGB, row 0 at the top
  std::vector<float> readDepth() const;  // reversed depth, GL's order (row 0 at the bottom)
  // The visibility buffer's first word per pixel (lib/visibility.glsl; packed: (draw + 1) << bits | triangle), GL's
  // order; empty unless render.gbuffer = visibility.
  std::vector<uint32_t> readVisibility() const;
  // The compute rasterizer's counters of the last frame (waits for the GPU): x triangles listed, y tile entries,
  // z triangles that did not fit the lists and drew themselves, summed over batches and passes; zeros otherwise.
  glm::uvec4 rasterCounts() const;
  GLuint ldrTexture() const { return targets_.ldr.get(); }

  gl::GpuTimers& timers() { return timers_; }
  std::vector<MemoryEntry> memory() const;
  const std::vector<gpu::GpuLight>& gpuLights() const { return lights_; }
  // Voxel GI state (null when voxel.enabled is off): volumes, counters of the stages that ran, validity flags.
  VoxelVolume* voxels() { return voxels_ ? &*voxels_ : nullptr; }
  void invalidateLighting();  // lights moved or changed: re-inject and rebuild mips next frame
  // Moves a mesh node (one flagged dynamic, typically) to a new world transform: its draws move, shadows are
  // re-rendered, and only the voxels it left and entered are voxelized again.
  void setNodeWorld(int node, const glm::mat4& world);
  class LightingPass& lightingPass() { return *lightingPass_; }  // tiled-culling statistics and test hooks
  const class LightGrid& lightGrid() const { return *grid_; }   // per-cell lists (forward, clustered)
  // Culling statistics of the last frame for the path in use (waits for the GPU); zeros for brute force.
  gpu::LightCullStats lightCullStats() const;
  int msaaSamples() const { return targets_.samples; }  // forward shading's real samples per pixel
  static int maxMsaaSamples();                          // what this driver supports for the forward targets

 private:
  void prepareLights();
  void resizeTargets(int width, int height);
  void allocateConeTargets();
  void uploadVoxelUniforms();
  void appendRandomLights();
  bool hasTransparentDraws() const;

  const Scene& scene_;
  Settings settings_;
  GpuScene gpuScene_;
  std::vector<gpu::GpuLight> lights_;
  gl::Buffer lightBuffer_, frameBuffer_;
  FrameTargets targets_;
  ShadowMaps shadows_;
  std::optional<VoxelVolume> voxels_;
  std::unique_ptr<class LightGrid> grid_;
  gl::Texture noShadowMaps_, blackTexture_;
  gl::Sampler noShadowSampler_;
  gl::GpuTimers timers_;
  std::vector<std::unique_ptr<Pass>> passes_;
  class LightingPass* lightingPass_ = nullptr;
};

}  // namespace lucent
