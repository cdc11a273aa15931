// The renderer: owns the scene's GPU data, the lights, the voxel volume's placement and the frame graph
// (render/frame_graph.h) of every pass (engine/passes/), and runs the graph once per render() call. The passes say
// what they need; the graph allocates it and runs what changed. docs/ARCHITECTURE.md draws the frame. Needs a
// current OpenGL 4.5 context.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_graph.h"
#include "render/light_grid.h"
#include "render/lights.h"
#include "scene/image_io.h"
#include "voxel/voxel_volume.h"

namespace lucent {

class LightingPass;

class Renderer {
 public:
  Renderer(const Scene& scene, const Settings& settings);  // throws Error for settings outside the table
  ~Renderer();

  void setSettings(const Settings& settings);  // validated against the settings table (throws Error)
  const Settings& settings() const { return settings_; }
  void render(const CameraView& camera, int width, int height);
  // Whether the light in the volume has converged (voxel.feedback: the bounce pass stopped), or there is nothing to
  // wait for (no feedback, or a fully dynamic frame that gathers every frame).
  bool settled() const;
  // Renders frames until settled() or maxFrames; returns the frames drawn (0 when already settled).
  int settle(const CameraView& camera, int width, int height, int maxFrames = 1000);

  ImageRGBA32F readHdr() const;          // linear radiance, row 0 at the top
  ImageRGBA8 readLdr() const;            // tone-mapped sRGB, row 0 at the top
  std::vector<float> readDepth() const;  // reversed depth, GL's order (row 0 at the bottom)
  // The visibility buffer's first word per pixel (lib/visibility.glsl; packed: (draw + 1) << bits | triangle), GL's
  // order; empty unless render.gbuffer = visibility.
  std::vector<uint32_t> readVisibility() const;
  // Per pixel the material of the surface seen (scene material index), -1 where none; row 0 at the top. Needs the
  // visibility G-buffer (render.gbuffer = visibility, deferred shading); empty otherwise.
  std::vector<int> readMaterials() const;
  // The compute rasterizer's counters of the last frame (waits for the GPU): x triangles listed, y tile entries,
  // z triangles that did not fit the lists and drew themselves, summed over batches and passes; zeros otherwise.
  glm::uvec4 rasterCounts() const;
  GLuint ldrTexture() const { return graph_.resources().texture(Res::ldr).get(); }
  const FrameResources& resources() const { return graph_.resources(); }  // tests and tools: the frame's textures

  gl::GpuTimers& timers() { return timers_; }
  std::vector<MemoryEntry> memory() const;
  const std::vector<gpu::GpuLight>& gpuLights() const { return lights_.lights; }
  // Voxel GI state (null when voxel.enabled is off): placement and counters of the stages that ran.
  VoxelVolume* voxels() { return voxels_ ? &*voxels_ : nullptr; }
  void invalidateLighting();  // lights moved or changed: shadows, injection and mips again next frame
  // Moves a mesh node (one flagged dynamic, typically) to a new world transform: its draws move, shadows are
  // re-rendered, and only the voxels it left and entered are voxelized again.
  void setNodeWorld(int node, const glm::mat4& world);
  // A deformed mesh node's vertices changed in the scene (the caller posed them: scene/animation.h deformMeshes): they
  // are uploaded, shadows re-rendered, and the voxels of the node's old and new bounds voxelized again.
  void updateNodeVertices(int node);
  LightingPass& lightingPass();                         // tiled-culling statistics and test hooks
  const LightGrid& lightGrid() const { return grid_; }  // per-cell lists (forward, clustered)
  // Culling statistics of the last frame for the path in use (waits for the GPU); zeros for brute force.
  gpu::LightCullStats lightCullStats();
  int msaaSamples() const { return samples_; }  // forward shading's real samples per pixel
  static int maxMsaaSamples();                  // what this driver supports for the forward targets
  // Every pass, in registration order (tests compile each pass's programs).
  std::vector<Pass*> passes() const { return graph_.passList(); }
  std::string describeGraph() const { return graph_.describe(); }  // the last frame's passes (frame_graph.h)

 private:
  // What moved geometry invalidates: shadows and re-voxelization of `moved` (world bounds before and after).
  void geometryMoved(int node, const Bounds& moved);
  const Scene& scene_;
  Settings settings_;
  Bounds movedGeometry_;  // what moved geometry left and entered since the last frame (Frame::movedGeometry)
  GpuScene gpuScene_;
  SceneLights lights_;
  gl::Buffer lightBuffer_, frameBuffer_;
  gl::Texture blackTexture_;
  std::optional<VoxelVolume> voxels_;
  LightGrid grid_;
  gl::GpuTimers timers_;
  FrameGraph graph_;
  std::vector<Res> changed_;  // inputs that changed since the last frame
  int width_ = 0, height_ = 0, samples_ = 1, warnedSamples_ = 0;
  unsigned primitiveBits_ = 0;  // the last frame's visibility packing (passes/targets.h)
};

}  // namespace lucent
