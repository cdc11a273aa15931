#include "api/lucent.h"

#include "render/renderer.h"

namespace lucent {

Engine::Engine(const Scene& scene, const Settings& settings) : renderer_(std::make_unique<Renderer>(scene, settings)) {}

Engine::~Engine() = default;

void Engine::setSettings(const Settings& settings) { renderer_->setSettings(settings); }

const Settings& Engine::settings() const { return renderer_->settings(); }

void Engine::render(const CameraView& camera, int width, int height) { renderer_->render(camera, width, height); }

int Engine::settle(const CameraView& camera, int width, int height, int maxFrames) {
  return renderer_->settle(camera, width, height, maxFrames);
}

ImageRGBA32F Engine::readHdr() const { return renderer_->readHdr(); }

ImageRGBA8 Engine::readLdr() const { return renderer_->readLdr(); }

std::vector<PassTime> Engine::passTimes() const {
  gl::GpuTimers& timers = renderer_->timers();
  timers.finish();
  std::vector<PassTime> out;
  for (const std::string& pass : timers.passOrder()) {
    std::vector<double> samples = timers.samples(pass);
    if (samples.empty()) continue;  // the driver's timer was unavailable (see `lucent render`)
    // The first frame pays for first-use costs (shader compilation, uploads), as in `lucent render`.
    if (samples.size() > 1) samples.erase(samples.begin());
    out.push_back({pass, gl::median(samples), samples.size()});
  }
  return out;
}

void Engine::setNodeWorld(int node, const glm::mat4& world) { renderer_->setNodeWorld(node, world); }

}  // namespace lucent
