#include "render/renderer.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <string_view>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/log.h"
#include "glsl/shared/bindings.h"
#include "lighting/forward_pass.h"
#include "lighting/light_assign_pass.h"
#include "lighting/light_grid.h"
#include "lighting/light_grid_cells_pass.h"
#include "platform/gl_info.h"
#include "render/gpu_light.h"
#include "render/passes/depth_prepass.h"
#include "render/passes/gbuffer_pass.h"
#include "render/passes/gbuffer_resolve_pass.h"
#include "render/passes/material_bin_pass.h"
#include "render/passes/visibility_pass.h"
#include "render/passes/visibility_raster_pass.h"
#include "render/passes/lighting_pass.h"
#include "render/passes/shadow_pass.h"
#include "render/passes/tonemap_pass.h"
#include "voxel/cone_sets.h"
#include "voxel/cone_upsample_pass.h"
#include "voxel/cone_gbuffer_pass.h"
#include "voxel/cone_trace_pass.h"
#include "voxel/inject_pass.h"
#include "voxel/wall_pass.h"
#include "voxel/mip_pass.h"
#include "voxel/voxel_debug_pass.h"
#include "voxel/voxelize_pass.h"

namespace lucent {

Renderer::Renderer(const Scene& scene, const Settings& settings)
    : scene_(scene), settings_(settings), gpuScene_(scene), grid_(std::make_unique<LightGrid>()) {
  validateSettings(settings_, "renderer");
  // Depth is reversed everywhere (render/camera.h): clip z in [0, 1], near = 1.
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  frameBuffer_ = gl::Buffer("frame uniforms", sizeof(gpu::FrameUniforms));
  noShadowMaps_ = gl::Texture("no shadow maps", {GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, 1, 1, 1, 1});
  noShadowSampler_ = gl::Sampler("no shadow maps comparison");
  noShadowSampler_.set(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  noShadowSampler_.set(GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
  blackTexture_ = gl::Texture("black", {GL_TEXTURE_2D, GL_RGBA16F, 1, 1, 1, 1});
  const float black[4] = {0, 0, 0, 0};
  glClearTexImage(blackTexture_.get(), 0, GL_RGBA, GL_FLOAT, black);
  prepareLights();
  if (settings_.voxel.enabled) voxels_.emplace(createVoxelVolume(scene_, settings_.voxel));
  passes_.push_back(std::make_unique<ShadowPass>());
  passes_.push_back(std::make_unique<VoxelizePass>());
  passes_.push_back(std::make_unique<VoxelWallPass>());
  passes_.push_back(std::make_unique<InjectPass>());
  passes_.push_back(std::make_unique<VoxelMipPass>());
  passes_.push_back(std::make_unique<DepthPrepass>());
  passes_.push_back(std::make_unique<GBufferPass>());
  passes_.push_back(std::make_unique<VisibilityPass>());
  passes_.push_back(std::make_unique<VisibilityRasterPass>());
  passes_.push_back(std::make_unique<MaterialBinPass>());
  passes_.push_back(std::make_unique<GBufferResolvePass>());
  passes_.push_back(std::make_unique<LightGridCellsPass>());
  passes_.push_back(std::make_unique<LightAssignPass>());
  passes_.push_back(std::make_unique<ConeGBufferPass>());
  passes_.push_back(std::make_unique<ConeTracePass>());
  passes_.push_back(std::make_unique<ConeUpsamplePass>());
  auto lighting = std::make_unique<LightingPass>();
  lightingPass_ = lighting.get();
  passes_.push_back(std::move(lighting));
  passes_.push_back(std::make_unique<ForwardPass>());
  passes_.push_back(std::make_unique<VoxelDebugPass>());
  passes_.push_back(std::make_unique<ToneMapPass>());
}

Renderer::~Renderer() = default;

void Renderer::setSettings(const Settings& settings) {
  validateSettings(settings, "renderer");
  const ShadowSettings& a = settings_.shadow;
  const ShadowSettings& b = settings.shadow;
  bool shadowsChanged = a.enabled != b.enabled || a.resolution != b.resolution || a.slopeBias != b.slopeBias ||
                        a.constantBias != b.constantBias || a.maxShadowedLights != b.maxShadowedLights;
  bool volumeChanged = voxelVolumeChanged(settings_.voxel, settings.voxel);
  bool bouncesChanged = settings_.voxel.bounces != settings.voxel.bounces;
  // The second bounce traces the diffuse cones per voxel (mip_pass.h): what shapes them re-runs it.
  const ConeSettings& ca = settings_.cone;
  const ConeSettings& cb = settings.cone;
  bool bounceConesChanged =
      settings.voxel.bounces == 2 &&
      (ca.diffuseCones != cb.diffuseCones || ca.apertureScale != cb.apertureScale || ca.stepFactor != cb.stepFactor ||
       ca.startOffset != cb.startOffset || ca.maxDistance != cb.maxDistance || ca.surfaceLift != cb.surfaceLift ||
       ca.sceneBounds != cb.sceneBounds || ca.occlusionThreshold != cb.occlusionThreshold ||
       settings_.render.background != settings.render.background);
  bool targetsChanged = settings_.render.shading != settings.render.shading ||
                        settings_.render.gbuffer != settings.render.gbuffer ||
                        settings_.render.visibilityPacking != settings.render.visibilityPacking ||
                        settings_.render.rasterizer != settings.render.rasterizer ||
                        settings_.render.rasterInt64 != settings.render.rasterInt64 ||
                        settings_.cone.downsample != settings.cone.downsample ||
                        (settings.render.shading == ShadingPath::forward && settings_.render.msaa != settings.render.msaa);
  const LightSettings& la = settings_.lights;
  const LightSettings& lb = settings.lights;
  bool randomLightsChanged = la.randomCount != lb.randomCount || la.randomSeed != lb.randomSeed ||
                             la.randomRange != lb.randomRange || la.randomIntensity != lb.randomIntensity;
  settings_ = settings;
  if (shadowsChanged || randomLightsChanged) prepareLights();
  if (randomLightsChanged && voxels_) voxels_->lightingValid = false;
  if ((bouncesChanged || bounceConesChanged) && voxels_) voxels_->lightingValid = false;
  if (volumeChanged) {
    voxels_.reset();
    if (settings_.voxel.enabled) voxels_.emplace(createVoxelVolume(scene_, settings_.voxel));
  }
  if (volumeChanged || targetsChanged) targets_ = FrameTargets{};  // reallocated for the new path on the next render
}

void Renderer::invalidateLighting() {
  prepareLights();
  if (voxels_) voxels_->lightingValid = false;
}

void Renderer::setNodeWorld(int node, const glm::mat4& world) {
  Bounds moved = gpuScene_.setNodeWorld(node, world);
  shadows_.valid = false;
  if (!voxels_ || moved.empty()) return;
  VoxelVolume& v = *voxels_;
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

void Renderer::uploadVoxelUniforms() {
  VoxelVolume& v = *voxels_;
  const ConeSettings& c = settings_.cone;
  const DiffuseCones& cones = diffuseCones(c.diffuseCones);
  gpu::VoxelUniforms u{};
  u.volumeMin = glm::vec4(v.min, v.voxelSize);
  u.volume = glm::vec4(static_cast<float>(v.resolution), 1.0f / static_cast<float>(v.resolution), v.size,
                       static_cast<float>(v.directionalLevels));
  u.modes = glm::uvec4(static_cast<uint32_t>(v.conservativeMode),
                       v.injection == InjectionMethod::shadowMapScatter ? LUCENT_INJECT_SCATTER : LUCENT_INJECT_GATHER,
                       v.hasEmission ? 1u : 0u, static_cast<uint32_t>(lights_.size()));
  u.emission = glm::vec4(v.emissionScale, 0.0f, 0.0f, 0.0f);
  u.cone = glm::vec4(c.startOffset, c.stepFactor, c.maxDistance * v.size, c.occlusionThreshold);
  u.coneShape = glm::vec4(std::tan(std::min(cones.halfAngle * c.apertureScale, 1.45f)), c.apertureScale,
                          static_cast<float>(cones.axes.size()), c.aoStrength);
  u.toggles =
      glm::uvec4(c.diffuse ? 1u : 0u, c.specular ? 1u : 0u, static_cast<uint32_t>(settings_.render.voxelViewLevel),
                 static_cast<uint32_t>(settings_.render.voxelViewDirection));
  u.sky = glm::vec4(settings_.render.background, c.surfaceLift);
  u.voxelization = glm::uvec4(settings_.voxel.exactCoverage ? 1u : 0u, 0u, 0u, 0u);
  // Beyond this box cone samples bring no light (cone.sceneBounds): the draws' current bounds grown by a voxel
  // (conservative voxelization reaches one past a triangle) and the start offset (a surface on the bounds starts its
  // cones inside), in volume coordinates; the whole volume without cone.sceneBounds or geometry.
  glm::vec3 sceneMin(0.0f), sceneMax(1.0f);
  if (c.sceneBounds) {
    Bounds drawn;
    for (const DrawItem& d : gpuScene_.draws()) drawn.extend(d.worldBounds);
    if (!drawn.empty()) {
      float margin = (1.0f + c.startOffset) * v.voxelSize;
      sceneMin = glm::clamp((drawn.min - margin - v.min) / v.size, 0.0f, 1.0f);
      sceneMax = glm::clamp((drawn.max + margin - v.min) / v.size, 0.0f, 1.0f);
    }
  }
  u.sceneMin = glm::vec4(sceneMin, 0.0f);
  u.sceneMax = glm::vec4(sceneMax, 0.0f);
  for (size_t i = 0; i < cones.axes.size(); ++i) u.coneDirections[i] = glm::vec4(cones.axes[i], cones.weights[i]);
  v.uniforms.update(&u, sizeof(u));
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_VOXEL, v.uniforms.get());
}

// Builds the GPU light list from the scene's light nodes and a shadow view per layer: directional lights get an
// orthographic box around the scene's bounding sphere, spot lights a frustum as wide as the outer cone, point lights
// six 90-degree frusta (a cube).
void Renderer::prepareLights() {
  lights_.clear();
  std::vector<gpu::GpuShadowView> views;
  std::vector<int> layersPerLight;
  glm::vec3 center = scene_.bounds.empty() ? glm::vec3(0.0f) : scene_.bounds.center();
  float radius = scene_.bounds.empty() ? 1.0f : std::max(0.5f * glm::length(scene_.bounds.extent()), 1e-4f);
  int resolution = settings_.shadow.resolution;
  int shadowed = 0;
  for (int nodeIndex : scene_.lightNodes) {
    const Node& node = scene_.nodes[static_cast<size_t>(nodeIndex)];
    const Light& light = scene_.lights[static_cast<size_t>(node.light)];
    gpu::GpuLight g = encodeLight(light, node.world);
    glm::vec3 position(g.positionRange), direction(g.directionType);
    if (settings_.shadow.enabled && shadowed < settings_.shadow.maxShadowedLights && !scene_.bounds.empty()) {
      ++shadowed;
      g.spotShadow.z = static_cast<float>(views.size());
      layersPerLight.push_back(light.type == LightType::point ? 6 : 1);
      auto perspectiveView = [&](glm::vec3 forward, float fov) {
        glm::vec3 up = std::abs(forward.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        // Near plane: 1/1000 of the far distance, so depth resolution is spent where receivers are.
        float farthest = glm::length(position - center) + radius;
        float zfar = light.range > 0.0f ? std::min(light.range, farthest) : farthest;
        float znear = std::max(zfar * 1e-3f, 1e-4f);
        gpu::GpuShadowView view{};
        view.viewProjection =
            perspectiveReversed(fov, 1.0f, znear, zfar) * glm::lookAt(position, position + forward, up);
        view.params = glm::vec4(2.0f * std::tan(0.5f * fov) / static_cast<float>(resolution), 1.0f, 0.0f, 0.0f);
        views.push_back(view);
      };
      if (light.type == LightType::directional) {
        glm::vec3 up = std::abs(direction.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        glm::vec3 eye = center - direction * (2.0f * radius);
        gpu::GpuShadowView view{};
        view.viewProjection =
            orthographicReversed(radius, radius, radius * 0.5f, radius * 3.5f) * glm::lookAt(eye, center, up);
        view.params = glm::vec4(2.0f * radius / static_cast<float>(resolution), 0.0f, 0.0f, 0.0f);
        views.push_back(view);
      } else if (light.type == LightType::spot) {
        perspectiveView(direction, std::min(2.0f * light.outerConeAngle + 0.05f, 3.0f));
      } else {
        // Cube faces in the order shadowLayer() (glsl/lib/shadows.glsl) selects them; slightly over 90 degrees so
        // PCF taps near a face edge stay inside that face.
        const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (const glm::vec3& axis : axes) perspectiveView(axis, 1.5707964f * 1.04f);
      }
    }
    lights_.push_back(g);
  }
  appendRandomLights();
  // llvmpipe ends an invocation's loops after 65,535 iterations in all (Mesa's LP_MAX_TGSI_LOOP_ITERATIONS), without
  // an error: a pixel that loops over more lights than that is missing the rest. The light grid's passes bound
  // their loops below it; shading loops over a pixel's lights cannot.
  const char* glRenderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  if (lights_.size() > 65535 && glRenderer && std::string_view(glRenderer).find("llvmpipe") != std::string_view::npos)
    log(LogLevel::warning,
        "{} lights: llvmpipe stops a shader's loops after 65,535 iterations, so pixels that loop over more lights "
        "(brute force, lists that overflow) miss some on this driver",
        lights_.size());
  static const gpu::GpuLight noLight{};
  lightBuffer_ = gl::Buffer("lights", std::max<size_t>(lights_.size(), 1) * sizeof(gpu::GpuLight),
                            lights_.empty() ? &noLight : lights_.data(), 0);

  // Only scenes with shadowed lights get shadow maps.
  int layers = static_cast<int>(views.size());
  if (layers == 0) {
    shadows_ = ShadowMaps{};
    static const gpu::GpuShadowView noView{};
    shadows_.viewBuffer = gl::Buffer("shadow views", sizeof(noView), &noView, 0);
    return;
  }
  shadows_.views = views;
  shadows_.layersPerLight = layersPerLight;
  shadows_.viewBuffer = gl::Buffer("shadow views", views.size() * sizeof(gpu::GpuShadowView), views.data(), 0);
  if (!shadows_.depth || shadows_.resolution != resolution || shadows_.depth.desc().depth != layers) {
    shadows_.resolution = resolution;
    shadows_.depth = gl::Texture(fmt::format("shadow maps {}x{}x{}", resolution, resolution, layers),
                                 {GL_TEXTURE_2D_ARRAY, GL_DEPTH_COMPONENT32F, resolution, resolution, layers, 1});
    shadows_.framebuffer = gl::Framebuffer("shadow maps");
    shadows_.framebuffer.setDrawBuffers(0);
    shadows_.compareSampler = gl::Sampler("shadow comparison");
    shadows_.compareSampler.set(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    shadows_.compareSampler.set(GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    shadows_.compareSampler.set(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    shadows_.compareSampler.set(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    shadows_.compareSampler.set(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    shadows_.compareSampler.set(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  shadows_.valid = false;
}

// lights.randomCount point lights, uniformly inside the scene's bounds, with random colours; the same seed gives the
// same lights (std::mt19937 and the uniform distributions below are fully specified for a given seed... except
// std::uniform_real_distribution, which is implementation-defined: Lucent is built with one standard library).
void Renderer::appendRandomLights() {
  const LightSettings& s = settings_.lights;
  if (s.randomCount <= 0) return;
  Bounds b = scene_.bounds;
  if (b.empty()) b.extend(glm::vec3(-1.0f)), b.extend(glm::vec3(1.0f));
  std::mt19937 random(static_cast<uint32_t>(s.randomSeed));
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  lights_.reserve(lights_.size() + static_cast<size_t>(s.randomCount));
  for (int i = 0; i < s.randomCount; ++i) {
    gpu::GpuLight g{};
    glm::vec3 p = b.min + glm::vec3(unit(random), unit(random), unit(random)) * b.extent();
    glm::vec3 color(unit(random), unit(random), unit(random));
    color /= std::max({color.x, color.y, color.z, 1e-3f});
    g.positionRange = glm::vec4(p, s.randomRange);
    g.directionType = glm::vec4(0.0f, 0.0f, -1.0f, static_cast<float>(LightType::point));
    g.color = glm::vec4(color * s.randomIntensity, 0.0f);
    g.spotShadow = glm::vec4(1.0f, 0.0f, -1.0f, 0.0f);
    lights_.push_back(g);
  }
}

// The cone-traced indirect light at full resolution and, with cone.downsample > 1, what the cones traced per block.
void Renderer::allocateConeTargets() {
  int width = targets_.width, height = targets_.height;
  targets_.indirectDiffuse = gl::Texture("indirect diffuse", {GL_TEXTURE_2D, GL_RGBA16F, width, height, 1, 1});
  targets_.indirectSpecular = gl::Texture("indirect specular", {GL_TEXTURE_2D, GL_RGBA16F, width, height, 1, 1});
  if (int d = settings_.cone.downsample; d > 1) {
    int w = (width + d - 1) / d, h = (height + d - 1) / d;
    targets_.coneDiffuse = gl::Texture("cone-traced diffuse (downsampled)", {GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, 1});
    targets_.coneSpecular = gl::Texture("cone-traced specular (downsampled)", {GL_TEXTURE_2D, GL_RGBA16F, w, h, 1, 1});
  }
}

// Allocates only what the shading path uses: the G-buffer and the cone-tracing targets for deferred shading; the
// forward framebuffer (multisampled with MSAA) for forward shading.
void Renderer::resizeTargets(int width, int height) {
  if (targets_.width == width && targets_.height == height) return;
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    fail("image size {}x{} is outside 1..16384", width, height);
  targets_ = FrameTargets{};
  targets_.width = width;
  targets_.height = height;
  targets_.hdr = gl::Texture("hdr", {GL_TEXTURE_2D, GL_RGBA16F, width, height, 1, 1});
  targets_.ldr = gl::Texture("ldr", {GL_TEXTURE_2D, GL_RGBA8, width, height, 1, 1});
  if (settings_.render.shading == ShadingPath::forward) {
    int samples = std::min(settings_.render.msaa, maxMsaaSamples());
    if (samples < settings_.render.msaa)
      log(LogLevel::warning, "render.msaa = {}: this driver renders at most {} samples to RGBA16F and 32-bit depth; using {}",
                 settings_.render.msaa, samples, samples);
    targets_.forwardFramebuffer = gl::Framebuffer("forward");
    if (samples > 1) {
      targets_.msaaColor = gl::Texture(fmt::format("forward radiance {}x MSAA", samples),
                                       {GL_TEXTURE_2D_MULTISAMPLE, GL_RGBA16F, width, height, 1, 1, samples});
      targets_.msaaDepth = gl::Texture(fmt::format("forward depth {}x MSAA", samples),
                                       {GL_TEXTURE_2D_MULTISAMPLE, GL_DEPTH_COMPONENT32F, width, height, 1, 1, samples});
      GLint actual = 0;
      glGetTextureLevelParameteriv(targets_.msaaColor.get(), 0, GL_TEXTURE_SAMPLES, &actual);
      targets_.samples = actual;
      targets_.forwardFramebuffer.attach(GL_COLOR_ATTACHMENT0, targets_.msaaColor);
      targets_.forwardFramebuffer.attach(GL_DEPTH_ATTACHMENT, targets_.msaaDepth);
      targets_.resolveFramebuffer = gl::Framebuffer("MSAA resolve");
      targets_.resolveFramebuffer.attach(GL_COLOR_ATTACHMENT0, targets_.hdr);
      targets_.resolveFramebuffer.setDrawBuffers(1);
      targets_.resolveFramebuffer.checkComplete("MSAA resolve");
    } else {
      targets_.depth = gl::Texture("forward depth", {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, width, height, 1, 1});
      targets_.forwardFramebuffer.attach(GL_COLOR_ATTACHMENT0, targets_.hdr);
      targets_.forwardFramebuffer.attach(GL_DEPTH_ATTACHMENT, targets_.depth);
    }
    targets_.forwardFramebuffer.setDrawBuffers(1);
    targets_.forwardFramebuffer.checkComplete("forward");
    if (voxels_) {
      // Cone tracing in compute over the opaque surfaces, as deferred shading does (ConeGBufferPass): the fragment
      // stage traced them 35x slower on compute-first GPUs (docs/BENCHMARKS.md, run 24).
      targets_.coneNormal = gl::Texture("cone g-buffer normal", {GL_TEXTURE_2D, GL_RGBA16, width, height, 1, 1});
      targets_.coneDepth = gl::Texture("cone g-buffer depth", {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, width, height, 1, 1});
      targets_.coneFramebuffer = gl::Framebuffer("cone g-buffer");
      targets_.coneFragmentDepth =
          gl::Texture("cone g-buffer fragment depth", {GL_TEXTURE_2D, GL_R32F, width, height, 1, 1});
      targets_.coneFramebuffer.attach(GL_COLOR_ATTACHMENT1, targets_.coneNormal);  // gbuffer.frag's normal output
      targets_.coneFramebuffer.attach(GL_COLOR_ATTACHMENT3, targets_.coneFragmentDepth);
      targets_.coneFramebuffer.attach(GL_DEPTH_ATTACHMENT, targets_.coneDepth);
      const GLenum buffers[4] = {GL_NONE, GL_COLOR_ATTACHMENT1, GL_NONE, GL_COLOR_ATTACHMENT3};
      glNamedFramebufferDrawBuffers(targets_.coneFramebuffer.get(), 4, buffers);
      targets_.coneFramebuffer.checkComplete("cone g-buffer");
      allocateConeTargets();
    }
    return;
  }
  targets_.albedo = gl::Texture("g-buffer albedo", {GL_TEXTURE_2D, GL_SRGB8_ALPHA8, width, height, 1, 1});
  targets_.normal = gl::Texture("g-buffer normal", {GL_TEXTURE_2D, GL_RGBA16, width, height, 1, 1});
  targets_.emissive = gl::Texture("g-buffer emissive", {GL_TEXTURE_2D, GL_R11F_G11F_B10F, width, height, 1, 1});
  // The visibility buffer packs draw and triangle into one 32-bit word when the draws and the largest draw's
  // triangles fit (half the bytes the hardware path writes per fragment, and what the compute rasterizer's 32-bit
  // atomics need), else two.
  bool visibility = usesVisibilityGBuffer(settings_);
  unsigned primitiveBits = 0;
  if (visibility) {
    uint32_t triangles = 1;
    for (const DrawItem& draw : gpuScene_.draws()) triangles = std::max(triangles, draw.indexCount / 3);
    auto bits = std::max(static_cast<unsigned>(std::bit_width(triangles - 1)), 1u);
    auto drawBits = static_cast<unsigned>(std::bit_width(gpuScene_.draws().size()));  // index + 1, up to the count
    bool fits = bits + drawBits <= 32;
    primitiveBits = settings_.render.visibilityPacking && fits ? bits : 0;
  }
  targets_.computeRaster =
      visibility && primitiveBits > 0 && settings_.render.rasterizer == VisibilityRasterizer::compute;
  // The compute rasterizer's resolve writes depth with image stores, which depth formats do not take.
  targets_.depth = targets_.computeRaster
                       ? gl::Texture("g-buffer depth (R32F)", {GL_TEXTURE_2D, GL_R32F, width, height, 1, 1})
                       : gl::Texture("g-buffer depth", {GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, width, height, 1, 1});
  if (voxels_) allocateConeTargets();
  if (!targets_.computeRaster) {
    targets_.gbufferFramebuffer = gl::Framebuffer("g-buffer");
    targets_.gbufferFramebuffer.attach(GL_COLOR_ATTACHMENT0, targets_.albedo);
    targets_.gbufferFramebuffer.attach(GL_COLOR_ATTACHMENT1, targets_.normal);
    targets_.gbufferFramebuffer.attach(GL_COLOR_ATTACHMENT2, targets_.emissive);
    targets_.gbufferFramebuffer.attach(GL_DEPTH_ATTACHMENT, targets_.depth);
    targets_.gbufferFramebuffer.setDrawBuffers(3);
    targets_.gbufferFramebuffer.checkComplete("g-buffer");
  }
  if (visibility) {
    targets_.visibilityPrimitiveBits = primitiveBits;
    GLenum format = targets_.visibilityPrimitiveBits > 0 ? GL_R32UI : GL_RG32UI;
    targets_.visibility = gl::Texture("visibility (draw, triangle)", {GL_TEXTURE_2D, format, width, height, 1, 1});
    // An integer texture is incomplete (texelFetch returns 0) unless both filters are GL_NEAREST.
    glTextureParameteri(targets_.visibility.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(targets_.visibility.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    targets_.albedoStorage = gl::Texture::view("g-buffer albedo (RGBA8 view)", targets_.albedo, GL_RGBA8);
    if (targets_.computeRaster) {
      // One or two passes (64- or 32-bit atomics) of (opaque draws + one batch per alpha-masked draw), counters for
      // each. The lists hold the triangles whose pixel-centre box is larger than LUCENT_RASTER_SMALL; what does not
      // fit draws itself (slower, counted). Room for 64 listed tiles per screen tile and a listed triangle per two
      // of those; the clip list has room for every triangle; 8 bytes per pixel either way.
      size_t batches = 1, sceneTriangles = 0;
      for (const DrawItem& draw : gpuScene_.draws()) {
        batches += gpuScene_.scene().materials[static_cast<size_t>(draw.material)].alphaMode == AlphaMode::mask;
        sceneTriangles += draw.indexCount / 3;
      }
      auto screenTiles = static_cast<size_t>((width + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE) *
                         static_cast<size_t>((height + LUCENT_RASTER_TILE - 1) / LUCENT_RASTER_TILE);
      targets_.rasterTileCapacity = static_cast<uint32_t>(std::max<size_t>(64 * screenTiles, 4096));
      targets_.rasterTriangleCapacity = targets_.rasterTileCapacity / 2;
      targets_.rasterCounters = gl::Buffer("compute rasterizer counters", 2 * batches * sizeof(gpu::RasterCounters));
      targets_.rasterTriangles = gl::Buffer("compute rasterizer triangles",
                                            targets_.rasterTriangleCapacity * sizeof(gpu::RasterTriangle));
      targets_.rasterTiles = gl::Buffer("compute rasterizer tiles", targets_.rasterTileCapacity * 2 * sizeof(uint32_t));
      targets_.rasterClipCapacity = static_cast<uint32_t>(std::max<size_t>(sceneTriangles, 1));
      targets_.rasterClipped = gl::Buffer("compute rasterizer clip list", targets_.rasterClipCapacity * 16);
      targets_.rasterInt64 = settings_.render.rasterInt64 && hasExtension("GL_NV_shader_atomic_int64") &&
                             hasExtension("GL_ARB_gpu_shader_int64");
      targets_.rasterPixels = gl::Buffer("compute rasterizer pixels",
                                         static_cast<size_t>(width) * static_cast<size_t>(height) * 8);
    } else {
      targets_.visibilityFramebuffer = gl::Framebuffer("visibility buffer");
      targets_.visibilityFramebuffer.attach(GL_COLOR_ATTACHMENT0, targets_.visibility);
      targets_.visibilityFramebuffer.attach(GL_DEPTH_ATTACHMENT, targets_.depth);
      targets_.visibilityFramebuffer.setDrawBuffers(1);
      targets_.visibilityFramebuffer.checkComplete("visibility buffer");
    }
    size_t materials = std::max<size_t>(gpuScene_.materialCount(), 1);
    targets_.materialBins = gl::Buffer("material bins", materials * sizeof(gpu::MaterialBin));
    // Each 8x8 tile is listed once per material it shows: at most min(64, materials) times.
    size_t tiles = static_cast<size_t>((width + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP) *
                   static_cast<size_t>((height + LUCENT_BIN_GROUP - 1) / LUCENT_BIN_GROUP);
    size_t perTile = std::min<size_t>(materials, LUCENT_BIN_GROUP * LUCENT_BIN_GROUP);
    targets_.materialTiles = gl::Buffer("tiles by material", tiles * perTile * 4);
  }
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

bool Renderer::hasTransparentDraws() const {
  for (const DrawItem& d : gpuScene_.draws())
    if (scene_.materials[static_cast<size_t>(d.material)].alphaMode == AlphaMode::blend) return true;
  return false;
}

gpu::LightCullStats Renderer::lightCullStats() const {
  if (LightGrid::used(settings_)) return grid_->stats();
  if (settings_.lights.culling == LightCulling::tiled && lightingPass_->tiledLastFrame()) return lightingPass_->stats();
  return gpu::LightCullStats{};
}

void Renderer::render(const CameraView& camera, int width, int height) {
  resizeTargets(width, height);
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
  u.counts = glm::uvec4(static_cast<uint32_t>(lights_.size()), static_cast<uint32_t>(settings_.render.debugView),
                        static_cast<uint32_t>(settings_.tonemap.op), heatScale);
  u.background = glm::vec4(settings_.render.background, 0.0f);
  u.shadow = glm::vec4(settings_.shadow.pcfRadius, settings_.shadow.normalOffset,
                       shadows_.resolution > 0 ? 1.0f / static_cast<float>(shadows_.resolution) : 0.0f, 0.0f);
  u.exposure = glm::vec4(std::exp2(settings_.tonemap.exposure), 0.0f, 0.0f, 0.0f);
  bool indirect = voxels_ && (settings_.cone.diffuse || settings_.cone.specular);
  u.indirect = glm::vec4(indirect ? 1.0f : 0.0f, settings_.cone.aoStrength, settings_.cone.indirectScale, 0.0f);
  frameBuffer_.update(&u, sizeof(u));
  glBindBufferBase(GL_UNIFORM_BUFFER, LUCENT_UBO_FRAME, frameBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_DRAWS, gpuScene_.drawBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_MATERIALS, gpuScene_.materialBuffer().get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_LIGHTS, lightBuffer_.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_SHADOW_VIEWS, shadows_.viewBuffer.get());

  bool shadows = settings_.shadow.enabled && shadows_.depth;
  glBindTextureUnit(LUCENT_TEX_SHADOW_MAPS, shadows ? shadows_.depth.get() : noShadowMaps_.get());
  glBindSampler(LUCENT_TEX_SHADOW_MAPS, shadows ? shadows_.compareSampler.get() : noShadowSampler_.get());
  glBindTextureUnit(LUCENT_TEX_INDIRECT_DIFFUSE, indirect ? targets_.indirectDiffuse.get() : blackTexture_.get());
  glBindTextureUnit(LUCENT_TEX_INDIRECT_SPECULAR, indirect ? targets_.indirectSpecular.get() : blackTexture_.get());
  glBindSampler(LUCENT_TEX_INDIRECT_DIFFUSE, 0);
  glBindSampler(LUCENT_TEX_INDIRECT_SPECULAR, 0);
  if (voxels_) {
    uploadVoxelUniforms();
    if (settings_.voxel.revoxelizeEveryFrame) voxels_->geometryValid = false;
  }

  bool grid = LightGrid::used(settings_);
  if (grid) {
    // The grid's depth slices span the near plane to the farthest corner of any draw's current bounds.
    glm::vec4 nearPoint = glm::inverse(camera.projection) * glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
    float nearDistance = -nearPoint.z / nearPoint.w, farDistance = 0.0f;
    for (const DrawItem& d : gpuScene_.draws())
      for (int corner = 0; corner < 8; ++corner) {
        glm::vec3 p((corner & 1) ? d.worldBounds.max.x : d.worldBounds.min.x,
                    (corner & 2) ? d.worldBounds.max.y : d.worldBounds.min.y,
                    (corner & 4) ? d.worldBounds.max.z : d.worldBounds.min.z);
        farDistance = std::max(farDistance, -(camera.view * glm::vec4(p, 1.0f)).z);
      }
    bool transparent = settings_.render.shading == ShadingPath::forward && hasTransparentDraws();
    grid_->prepare(settings_, width, height, static_cast<uint32_t>(lights_.size()), nearDistance, farDistance,
                   transparent, targets_.samples);
  }
  uint32_t bounded = 0;
  for (const gpu::GpuLight& light : lights_)
    bounded += static_cast<int>(light.directionType.w) != LUCENT_LIGHT_DIRECTIONAL && light.positionRange.w > 0.0f;
  Frame frame{settings_, gpuScene_, timers_, targets_, shadows_, u, voxels_ ? &*voxels_ : nullptr,
              grid ? grid_.get() : nullptr, bounded};
  timers_.beginFrame();
  for (const auto& pass : passes_) {
    if (!pass->shouldRun(frame)) continue;
    gl::PassScope scope(timers_, pass->name());
    pass->execute(frame);
  }
}

ImageRGBA32F Renderer::readHdr() const {
  ImageRGBA32F image{targets_.width, targets_.height, {}};
  std::vector<float> raw(static_cast<size_t>(image.width) * image.height * 4);
  glGetTextureImage(targets_.hdr.get(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(raw.size() * sizeof(float)),
                    raw.data());
  image.pixels.resize(raw.size());
  size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)  // GL's row 0 is the bottom
    std::copy_n(&raw[static_cast<size_t>(image.height - 1 - y) * row], row,
                &image.pixels[static_cast<size_t>(y) * row]);
  return image;
}

ImageRGBA8 Renderer::readLdr() const {
  ImageRGBA8 image{targets_.width, targets_.height, {}};
  std::vector<uint8_t> raw(static_cast<size_t>(image.width) * image.height * 4);
  glGetTextureImage(targets_.ldr.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(raw.size()), raw.data());
  image.pixels.resize(raw.size());
  size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&raw[static_cast<size_t>(image.height - 1 - y) * row], row,
                &image.pixels[static_cast<size_t>(y) * row]);
  return image;
}

std::vector<float> Renderer::readDepth() const {
  if (!targets_.depth) return {};  // forward shading with MSAA keeps only multisampled depth
  std::vector<float> depth(static_cast<size_t>(targets_.width) * static_cast<size_t>(targets_.height));
  glGetTextureImage(targets_.depth.get(), 0, targets_.computeRaster ? GL_RED : GL_DEPTH_COMPONENT, GL_FLOAT,
                    static_cast<GLsizei>(depth.size() * 4), depth.data());
  return depth;
}

std::vector<uint32_t> Renderer::readVisibility() const {
  if (!targets_.visibility) return {};
  size_t pixels = static_cast<size_t>(targets_.width) * static_cast<size_t>(targets_.height);
  bool packed = targets_.visibilityPrimitiveBits > 0;
  std::vector<uint32_t> words(pixels * (packed ? 1 : 2));
  glGetTextureImage(targets_.visibility.get(), 0, packed ? GL_RED_INTEGER : GL_RG_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(words.size() * 4), words.data());
  if (packed) return words;
  std::vector<uint32_t> first(pixels);
  for (size_t p = 0; p < pixels; ++p) first[p] = words[2 * p];
  return first;
}

glm::uvec4 Renderer::rasterCounts() const {
  glm::uvec4 sum(0);
  if (!targets_.computeRaster) return sum;
  std::vector<gpu::RasterCounters> counters(targets_.rasterCounters.bytes() / sizeof(gpu::RasterCounters));
  glGetNamedBufferSubData(targets_.rasterCounters.get(), 0, static_cast<GLsizeiptr>(targets_.rasterCounters.bytes()),
                          counters.data());
  for (const gpu::RasterCounters& c : counters) sum += c.counts;
  return sum;
}

std::vector<MemoryEntry> Renderer::memory() const {
  std::vector<MemoryEntry> entries;
  if (settings_.render.shading == ShadingPath::deferred) {
    size_t gbuffer =
        targets_.albedo.bytes() + targets_.normal.bytes() + targets_.emissive.bytes() + targets_.depth.bytes();
    entries.push_back({fmt::format("g-buffer ({} B/pixel)", kGBufferBytesPerPixel), gbuffer});
    if (targets_.visibility)
      entries.push_back({fmt::format("visibility buffer ({} B/pixel), material bins and tile lists",
                                     targets_.visibilityPrimitiveBits > 0 ? 4 : 8),
                         targets_.visibility.bytes() + targets_.materialBins.bytes() + targets_.materialTiles.bytes()});
    if (targets_.computeRaster)
      entries.push_back({"compute rasterizer lists and pixels",
                         targets_.rasterCounters.bytes() + targets_.rasterTriangles.bytes() +
                             targets_.rasterTiles.bytes() + targets_.rasterPixels.bytes() +
                             targets_.rasterClipped.bytes()});
  } else {
    entries.push_back({fmt::format("forward radiance + depth ({}x MSAA)", targets_.samples),
                       targets_.msaaColor.bytes() + targets_.msaaDepth.bytes() + targets_.depth.bytes()});
    if (targets_.coneNormal)
      entries.push_back({"cone g-buffer (normal RGBA16, depth, fragment depth R32F)",
                         targets_.coneNormal.bytes() + targets_.coneDepth.bytes() + targets_.coneFragmentDepth.bytes()});
  }
  if (LightGrid::used(settings_)) {
    entries.push_back({"light grid cells, headers, scan, large lights", grid_->bytes() - grid_->listBytes()});
    entries.push_back({"light grid lists (pool)", grid_->listBytes()});
  }
  entries.push_back({"hdr target (RGBA16F)", targets_.hdr.bytes()});
  entries.push_back({"ldr target (RGBA8)", targets_.ldr.bytes()});
  entries.push_back({fmt::format("shadow maps ({} layer(s))", shadows_.views.size()), shadows_.depth.bytes()});
  entries.push_back({"scene geometry", gpuScene_.geometryBytes()});
  entries.push_back({"scene textures (with mips)", gpuScene_.textureBytes()});
  if (voxels_) {
    for (const auto& [name, bytes] : voxels_->memory()) entries.push_back({name, bytes});
    entries.push_back(
        {"indirect diffuse + specular targets", targets_.indirectDiffuse.bytes() + targets_.indirectSpecular.bytes() +
                                                    targets_.coneDiffuse.bytes() + targets_.coneSpecular.bytes()});
  }
  entries.push_back(
      {"draws, materials, lights, frame", gpuScene_.bufferBytes() + lightBuffer_.bytes() + frameBuffer_.bytes()});
  return entries;
}

}  // namespace lucent
