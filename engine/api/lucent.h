// Lucent's interface for programs that embed it (installed as <lucent/lucent.h>; `find_package(Lucent)`, target
// Lucent::engine). A program makes a GL 4.5 context current (HeadlessContext, or its own window's), loads a scene
// (loadGltf), chooses settings (Settings, applyPreset, applySetting) and a camera (sceneCamera, framingCamera), and
// renders with an Engine; the images come back as linear radiance or tone-mapped sRGB (writePng, writeExr).
// Errors the user can act on (a broken file, a setting out of range, a GPU limit) are thrown as lucent::Error with
// one line that names the file or setting. examples/embed shows the whole of it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "platform/gl_context.h"
#include "render/camera.h"
#include "render/settings.h"
#include "scene/gltf_loader.h"
#include "scene/image_io.h"

namespace lucent {

class Renderer;

struct PassTime {
  std::string pass;
  double medianMs = 0.0;  // median of the frames' GPU timer queries
  size_t frames = 0;      // how many frames it is the median of
};

// One scene with one set of settings, drawn into offscreen targets of the context current on this thread. The
// scene must outlive the engine. Settings outside the settings table are refused (Error).
class Engine {
 public:
  Engine(const Scene& scene, const Settings& settings);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void setSettings(const Settings& settings);
  const Settings& settings() const;
  // One frame. With voxel.feedback the bounce light converges over frames: settle() draws until it has (or
  // maxFrames) and returns the frames drawn.
  void render(const CameraView& camera, int width, int height);
  int settle(const CameraView& camera, int width, int height, int maxFrames = 1000);
  ImageRGBA32F readHdr() const;  // linear radiance, row 0 at the top
  ImageRGBA8 readLdr() const;    // tone-mapped sRGB, row 0 at the top
  std::vector<PassTime> passTimes() const;
  // Moves a mesh node to a new world transform; only what it left and entered is voxelized again.
  void setNodeWorld(int node, const glm::mat4& world);

 private:
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace lucent
