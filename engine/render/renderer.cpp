#include "render/renderer.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "core/log.h"
#include "glsl/shared/bindings.h"
#include "passes/lighting.h"
#include "passes/registry.h"
#include "passes/targets.h"

namespace lucent {

Renderer::Renderer(const Scene& scene, const Settings& settings)
    : scene_(scene), settings_(settings), gpuScene_(scene) {
  validateSettings(settings_, "renderer");
  // Depth is reversed everywhere (render/camera.h): clip z in [0, 1], near = 1.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  frameBuffer_ = gl::Buffer("frame uniforms", sizeof(gpu::FrameUniforms));
  blackTexture_ = gl::Texture("black", {GL_TEXTURE_2D, GL_RGBA16F, 1, 1, 1, 1});
  const float black[4] = {0, 0, 0, 0};
  glClearTexImage(blackTexture_.get(), 0, GL_RGBA, GL_FLOAT, black);
  invalidateLighting();
  if (settings_.voxel.enabled) voxels_.emplace(createVoxelVolume(scene_, settings_));
  for (std::unique_ptr<Pass>& pass : makePasses()) graph_.add(std::move(pass));
}

Renderer::~Renderer() = default;

void Renderer::setSettings(const Settings& settings) {
  validateSettings(settings, "renderer");
  bool relight = lightsChanged(settings_, settings);
  settings_ = settings;
  if (relight) invalidateLighting();
  if (settings_.voxel.enabled && !voxels_) voxels_.emplace(createVoxelVolume(scene_, settings_));
  if (!settings_.voxel.enabled) voxels_.reset();
}

void Renderer::invalidateLighting() {
  lights_ = buildLights(scene_, settings_);
  static const gpu::GpuLight noLight{};
  const std::vector<gpu::GpuLight>& l = lights_.lights;
  if (uint64_t limit = gl::storageBlockLimit(); l.size() * sizeof(gpu::GpuLight) > limit)
    fail("{}: {} lights take {} MiB, more than this GPU's GL_MAX_SHADER_STORAGE_BLOCK_SIZE ({} MiB)", scene_.name,
         l.size(), (l.size() * sizeof(gpu::GpuLight)) >> 20, limit >> 20);
  lightBuffer_ =
      gl::Buffer("lights", std::max<size_t>(l.size(), 1) * sizeof(gpu::GpuLight), l.empty() ? &noLight : l.data(), 0);
  changed_.push_back(Res::lights);
}

void Renderer::setNodeWorld(int node, const glm::mat4& world) {
  geometryMoved(node, gpuScene_.setNodeWorld(node, world));
}

void Renderer::updateNodeVertices(int node) { geometryMoved(node, gpuScene_.updateNodeVertices(node)); }

void Renderer::geometryMoved(int node, const Bounds& moved) {
  changed_.push_back(Res::geometry);
  movedGeometry_.extend(moved);
  if (!voxels_ || moved.empty()) return;
  VoxelVolume& v = *voxels_;
  markMovedBricks(v, gpuScene_, node);  // a pool that grows is made again, and everything voxelized
  // Grow by a voxel: conservative voxelization reaches into the neighbours of the voxels a triangle touches.
  glm::ivec3 lo = glm::clamp(glm::ivec3(glm::floor((moved.min - v.min) / v.voxelSize)) - 1, 0, v.resolution);
  glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((moved.max - v.min) / v.voxelSize)) + 2, 0, v.resolution);
  if (glm::any(glm::greaterThanEqual(lo, hi))) return;  // outside the volume
  if (v.regionPending) {
    lo = glm::min(lo, v.regionMin);
    hi = glm::max(hi, v.regionMax);
  }
  v.regionPending = true;
  v.regionMin = lo;
  v.regionMax = hi;
}

// The most samples both forward targets (RGBA16F colour, 32-bit float depth) support on this driver.
int Renderer::maxMsaaSamples() {
  GLint color = 0, depth = 0, limit = 0;
  glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &color);
  glGetIntegerv(GL_MAX_DEPTH_TEXTURE_SAMPLES, &depth);
  glGetIntegerv(GL_MAX_SAMPLES, &limit);
  GLint formats[2] = {0, 0};
  glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, GL_SAMPLES, 1, &formats[0]);  // largest first
  glGetInternalformativ(GL_TEXTURE_2D_MULTISAMPLE, GL_DEPTH_COMPONENT32F, GL_SAMPLES, 1, &formats[1]);
  return std::max(1, std::min({color, depth, limit, formats[0], formats[1]}));
}

LightingPass& Renderer::lightingPass() { return graph_.pass<LightingPass>(); }

gpu::LightCullStats Renderer::lightCullStats() {
  if (LightGrid::used(settings_)) return grid_.stats();
  if (settings_.lights.culling == LightCulling::tiled && lightingPass().tiledLastFrame()) return lightingPass().stats();
  return gpu::LightCullStats{};
}

void Renderer::render(const CameraView& camera, int width, int height) {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    fail("image size {}x{} is outside 1..16384", width, height);
  width_ = width, height_ = height;
  int samples = 1;
  if (settings_.render.shading == ShadingPath::forward) {
    samples = std::min(settings_.render.msaa, maxMsaaSamples());
    if (samples < settings_.render.msaa && warnedSamples_ != settings_.render.msaa)
      log(LogLevel::warning, "{} = {}: this driver renders at most {} samples to RGBA16F and 32-bit depth; using {}",
          settingKey(settings_, &settings_.render.msaa), settings_.render.msaa, samples, samples);
    warnedSamples_ = settings_.render.msaa;
  }
  uint32_t lightCount = static_cast<uint32_t>(lights_.lights.size());
  gpu::FrameUniforms u{};
  u.view = camera.view;
  u.projection = camera.projection;
  u.viewProjection = camera.projection * camera.view;
  u.inverseViewProjection = glm::inverse(u.viewProjection);
  u.cameraPosition = camera.orthographic ? glm::vec4(camera.forward, 1.0f) : glm::vec4(camera.position, 0.0f);
  u.viewport = glm::vec4(width, height, 1.0f / static_cast<float>(width), 1.0f / static_cast<float>(height));
  // counts.w: the light-count heat map's full scale (0 for brute force: every pixel takes every light).
  uint32_t heatScale =
      settings_.lights.culling == LightCulling::bruteForce ? 0u : static_cast<uint32_t>(settings_.lights.tileCapacity);
  u.counts = glm::uvec4(lightCount, static_cast<uint32_t>(settings_.render.debugView),
                        static_cast<uint32_t>(settings_.tonemap.op), heatScale);
  u.background = glm::vec4(settings_.render.background, scene_.environment.present() ? 1.0f : 0.0f);
  const ShadowViews& shadows = lights_.shadows;
  u.shadow = glm::vec4(settings_.shadow.pcfRadius, settings_.shadow.normalOffset,
                       shadows.resolution > 0 ? 1.0f / static_cast<float>(shadows.resolution) : 0.0f, 0.0f);
  u.exposure = glm::vec4(std::exp2(settings_.tonemap.exposure), 0.0f, 0.0f, 0.0f);
  bool indirect = voxels_ && (settings_.cone.diffuse || settings_.cone.specular);
  u.indirect = glm::vec4(indirect ? 1.0f : 0.0f, settings_.cone.aoStrength, settings_.cone.indirectScale, 0.0f);
  frameBuffer_.update(&u, sizeof(u));
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_FRAME, frameBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_DRAWS, gpuScene_.drawBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIALS, gpuScene_.materialBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_COLORS, gpuScene_.colorBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SCENE_TEXCOORDS1, gpuScene_.texcoord1Buffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_LIGHTS, lightBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SHADOW_VIEWS, shadows.viewBuffer.get());
  if (voxels_) {
    placeVoxelVolume(*voxels_, scene_, settings_);
    updateVoxelBricks(*voxels_, gpuScene_, settings_);
    updateVoxelUniforms(*voxels_, settings_, gpuScene_, lightCount);
  }
  uint32_t bounded = 0;
  for (const gpu::GpuLight& light : lights_.lights)
    bounded += static_cast<int>(light.directionType.w) != LUCENT_LIGHT_DIRECTIONAL && light.positionRange.w > 0.0f;
  Frame frame{settings_,
              gpuScene_,
              timers_,
              graph_.resources(),
              u,
              width,
              height,
              shadows,
              voxels_ ? &*voxels_ : nullptr,
              LightGrid::used(settings_) ? &grid_ : nullptr,
              lightCount,
              bounded,
              samples,
              blackTexture_.get()};
  frame.movedGeometry = movedGeometry_;
  frame.lightsChanged = std::find(changed_.begin(), changed_.end(), Res::lights) != changed_.end();
  movedGeometry_ = Bounds{};
  changed_.push_back(Res::camera);
  graph_.run(frame, changed_);
  changed_.clear();
  samples_ = forwardSamples(frame);
  primitiveBits_ = visibilityLayout(frame).primitiveBits;
}

bool Renderer::settled() const {
  // A fully dynamic frame (re-voxelized every frame) gathers every frame: there is nothing to wait for.
  return !voxels_ || !settings_.voxel.feedback || settings_.voxel.revoxelizeEveryFrame || voxels_->feedbackSettled;
}

int Renderer::settle(const CameraView& camera, int width, int height, int maxFrames) {
  int frames = 0;
  // The first frame lets the graph see what changed.
  while (frames < maxFrames && (frames == 0 || !settled()) && !settings_.voxel.revoxelizeEveryFrame) {
    render(camera, width, height);
    ++frames;
  }
  return frames;
}

std::vector<MemoryEntry> Renderer::memory() const {
  std::vector<MemoryEntry> entries = graph_.memory();
  entries.push_back({"scene geometry", gpuScene_.geometryBytes()});
  entries.push_back({"scene textures (with mips)", gpuScene_.textureBytes()});
  size_t buffers = gpuScene_.bufferBytes() + lightBuffer_.bytes() + frameBuffer_.bytes() +
                   lights_.shadows.viewBuffer.bytes() + grid_.bytes();
  if (voxels_) buffers += voxels_->uniforms.bytes() + voxels_->stats.bytes();
  entries.push_back({"draws, materials, lights, uniforms", buffers});
  return entries;
}

}  // namespace lucent
