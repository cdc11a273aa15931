// The shape of every pass (the frame-graph idea of Falcor and Filament, kept small): a pass says whether it is part
// of this frame (enabled), declares what it reads, writes and creates and which settings it depends on (declare),
// and draws or dispatches (execute). The frame graph (render/frame_graph.h) allocates the resources from the
// declarations, orders the passes by them, and runs a pass only when something it depends on changed.
#pragma once

#include <fmt/format.h>

#include <cstring>
#include <string>
#include <vector>

#include "gl/timer.h"
#include "glsl/shared/types.h"
#include "passes/resources.h"
#include "render/gpu_scene.h"
#include "render/settings.h"
#include "shader/program.h"

namespace lucent {

class FrameResources;
class LightGrid;
struct ShadowViews;
struct VoxelVolume;

struct MemoryEntry {
  std::string resource;
  size_t bytes;
};

// What one frame's passes share: settings, the scene, the frame's uniforms, the graph's resources, and the state of
// the parts that live across frames (voxel volume placement and counters, shadow views, the light grid's layout).
struct Frame {
  const Settings& settings;
  const GpuScene& scene;
  gl::GpuTimers& timers;
  FrameResources& resources;
  const gpu::FrameUniforms& uniforms;
  int width = 0, height = 0;
  const ShadowViews& shadows;
  VoxelVolume* voxels = nullptr;  // null when voxel GI is off
  LightGrid* grid = nullptr;      // null unless shading reads per-cell lists of the light grid
  uint32_t lightCount = 0;
  uint32_t boundedLights = 0;  // lights with a finite range: the only ones culling can reject
  int msaaSamples = 1;         // forward shading's samples per pixel (render.msaa within the driver's limits)
  GLuint blackTexture = 0;     // a 1x1 RGBA16F zero, bound where indirect light is absent
  // Since the last frame: the world bounds that moved geometry left and entered (empty when none moved), and
  // whether the lights changed. Passes that read Res::geometry may redo only that region when nothing else changed.
  Bounds movedGeometry{};
  bool lightsChanged = false;
  // Set for the pass that runs: true when it runs because it is new to the frame, its settings changed, or what it
  // creates was (re)allocated or runs every frame; false when only something it reads changed.
  bool fullRun = true;
  // Set for the pass that runs: true when it runs only because it (or a pass before it) runs every frame.
  bool forcedOnly = false;
};

class PassBuilder {
 public:
  PassBuilder(const Settings& settings) : settings_(settings) {}  // NOLINT(google-explicit-constructor)
  void read(Res r) { reads.push_back(r); }
  void write(Res r) { writes.push_back(r); }
  void create(Res r, ResourceDesc desc) {
    writes.push_back(r);
    creates.emplace_back(r, std::move(desc));
  }
  // Reads r and rewrites it in place so that it stays what its writer made of it (the bounce light swapped in the
  // radiance volume): unlike read + write, running again does not need r's writer to run first.
  void update(Res r) {
    reads.push_back(r);
    writes.push_back(r);
    updates.push_back(r);
  }
  // The pass runs again when this setting (a member of the frame's settings) changes.
  template <class T>
  void setting(const T& field) {
    const char* base = reinterpret_cast<const char*>(&settings_);
    const char* at = reinterpret_cast<const char*>(&field);
    settingBytes.insert(settingBytes.end(), at, at + sizeof(T));
    settingOffsets.push_back(static_cast<size_t>(at - base));
  }
  void everyFrame() { always = true; }

  std::vector<Res> reads, writes, updates;
  std::vector<std::pair<Res, ResourceDesc>> creates;
  std::vector<char> settingBytes;
  std::vector<size_t> settingOffsets;
  bool always = false;

 private:
  const Settings& settings_;
};

class Pass {
 public:
  virtual ~Pass() = default;
  virtual const char* name() const = 0;
  virtual bool enabled(const Frame& frame) const = 0;
  virtual void declare(PassBuilder& builder, const Frame& frame) const = 0;
  virtual void execute(Frame& frame) = 0;
  // Every program the pass can build (each variant combination), for the test that compiles them all.
  virtual std::vector<gl::ProgramDesc> programs() const = 0;
  // GPU memory the pass owns outside the graph's resources.
  virtual std::vector<MemoryEntry> memory() const { return {}; }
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

// Whether voxel GI traces cones this frame (voxels exist and a cone term is on).
inline bool tracesCones(const Frame& frame) {
  return frame.voxels && (frame.settings.cone.diffuse || frame.settings.cone.specular);
}

}  // namespace lucent
