#include "voxel/voxel_volume.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "glsl/shared/bindings.h"
#include "passes/pass.h"
#include "platform/gl_info.h"
#include "render/frame_graph.h"
#include "voxel/cone_sets.h"

namespace lucent {

VoxelVolume createVoxelVolume(const Scene& scene, const Settings& settings) {
  VoxelVolume v;
  for (const Material& m : scene.materials)
    if (m.emits())
      v.emissionScale = std::max(
          v.emissionScale, m.emissiveStrength * std::max({m.emissiveFactor.x, m.emissiveFactor.y, m.emissiveFactor.z}));
  v.hasEmission =
      std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.emits(); });
  v.dummy = gl::Texture("voxel absent 1^3", {GL_TEXTURE_3D, GL_R32UI, 1, 1, 1, 1});
  v.trilinear = gl::Sampler("voxel trilinear");
  v.trilinear.set(GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  v.trilinear.set(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  // Clamp to edge, not to a transparent border: a wall on the volume's boundary must stay opaque to samples that
  // straddle the boundary, or coarse cones tunnel out of closed rooms.
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R}) v.trilinear.set(wrap, GL_CLAMP_TO_EDGE);
  v.nearest = gl::Sampler("voxel nearest");
  v.nearest.set(GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  v.nearest.set(GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  v.uniforms = gl::Buffer("voxel uniforms", sizeof(gpu::VoxelUniforms));
  gpu::VoxelStats zero{};
  v.stats = gl::Buffer("voxel stats", sizeof(zero), &zero, GL_DYNAMIC_STORAGE_BIT | GL_MAP_READ_BIT);
  const uint32_t unused = LUCENT_BRICK_UNUSED;
  v.noBrickList = gl::Buffer("voxel brick list (dense: none)", sizeof(unused), &unused, 0);
  placeVoxelVolume(v, scene, settings);
  return v;
}

void placeVoxelVolume(VoxelVolume& v, const Scene& scene, const Settings& settings) {
  const VoxelSettings& s = settings.voxel;
  v.resolution = s.resolution;
  glm::vec3 center;
  if (s.volumeSize > 0.0f) {
    v.size = s.volumeSize;
    center = s.volumeCenter;
  } else {
    Bounds bounds = scene.bounds;
    if (bounds.empty()) bounds.extend(glm::vec3(-0.5f)), bounds.extend(glm::vec3(0.5f));
    glm::vec3 extent = bounds.extent();
    float side = std::max({extent.x, extent.y, extent.z, 1e-3f});
    v.size = side * (1.0f + 2.0f / static_cast<float>(v.resolution));  // a voxel of margin on each side
    center = bounds.center();
  }
  v.voxelSize = v.size / static_cast<float>(v.resolution);
  v.storage = static_cast<int>(s.storage);
  v.min = center - glm::vec3(0.5f * v.size);
  v.directionalLevels = gl::mipLevelCount(v.resolution / 2, v.resolution / 2, v.resolution / 2);
  bool hardware = hasExtension("GL_NV_conservative_raster");
  switch (s.conservative) {
    case ConservativeMode::automatic:
      v.conservativeMode = hardware ? LUCENT_CONSERVATIVE_HARDWARE : LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
      break;
    case ConservativeMode::hardware:
      if (!hardware)
        fail("{} = hardware needs GL_NV_conservative_raster, which this GL lacks",
             settingKey(settings, &settings.voxel.conservative));
      v.conservativeMode = LUCENT_CONSERVATIVE_HARDWARE;
      break;
    case ConservativeMode::geometryShader:
      v.conservativeMode = LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
      break;
    case ConservativeMode::off:
      v.conservativeMode = LUCENT_CONSERVATIVE_OFF;
      break;
  }
}

void updateVoxelUniforms(VoxelVolume& v, const Settings& settings, const GpuScene& scene, uint32_t lightCount) {
  const ConeSettings& c = settings.cone;
  const DiffuseCones& cones = diffuseCones(c.diffuseCones);
  gpu::VoxelUniforms u{};
  u.volumeMin = glm::vec4(v.min, v.voxelSize);
  u.volume = glm::vec4(static_cast<float>(v.resolution), 1.0f / static_cast<float>(v.resolution), v.size,
                       static_cast<float>(v.directionalLevels));
  u.modes = glm::uvec4(
      static_cast<uint32_t>(v.conservativeMode),
      settings.voxel.injection == InjectionMethod::shadowMapScatter ? LUCENT_INJECT_SCATTER : LUCENT_INJECT_GATHER,
      v.hasEmission ? 1u : 0u, lightCount);
  u.emission = glm::vec4(v.emissionScale, scene.scene().environment.present() ? 1.0f : 0.0f, 0.0f, 0.0f);
  u.cone = glm::vec4(c.startOffset, c.stepFactor, c.maxDistance * v.size, c.occlusionThreshold);
  u.coneShape = glm::vec4(std::tan(std::min(cones.halfAngle * c.apertureScale, 1.45f)), c.apertureScale,
                          static_cast<float>(cones.axes.size()), c.aoStrength);
  u.toggles =
      glm::uvec4(c.diffuse ? 1u : 0u, c.specular ? 1u : 0u, static_cast<uint32_t>(settings.render.voxelViewLevel),
                 static_cast<uint32_t>(settings.render.voxelViewDirection));
  u.sky = glm::vec4(settings.render.background, c.surfaceLift);
  u.voxelization = glm::uvec4(settings.voxel.exactCoverage ? 1u : 0u, settings.voxel.feedback ? 1u : 0u,
                              static_cast<uint32_t>(v.storage), tracedRadianceInBricks(v, settings) ? 1u : 0u);
  // Beyond this box cone samples bring no light (cone.sceneBounds): the draws' current bounds grown by a voxel
  // (conservative voxelization reaches one past a triangle) and the start offset (a surface on the bounds starts its
  // cones inside), in volume coordinates; the whole volume without cone.sceneBounds or geometry.
  glm::vec3 sceneMin(0.0f), sceneMax(1.0f);
  if (c.sceneBounds) {
    Bounds drawn;
    for (const DrawItem& d : scene.draws()) drawn.extend(d.worldBounds);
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

namespace {
// How far past a triangle the voxelizer writes, in voxels: the candidate's neighbours without exact coverage (with
// conservative rasterization), else only voxels the triangle overlaps; a twentieth of a voxel more for rounding.
float brickMargin(const VoxelVolume& v, const Settings& settings) {
  const VoxelSettings& s = settings.voxel;
  bool neighbours =
      s.voxelizer == Voxelizer::rasterizer && v.conservativeMode != LUCENT_CONSERVATIVE_OFF && !s.exactCoverage;
  return (neighbours ? 1.0f : 0.0f) + 0.05f;
}

uint32_t markDraw(BrickMap& map, const GpuScene& scene, const DrawItem& draw) {
  uint32_t added = 0;
  forEachTriangle(scene.scene(), draw.firstIndex, draw.indexCount, draw.baseVertex, draw.world,
                  [&](glm::vec3 a, glm::vec3 b, glm::vec3 c) { added += markTriangle(map, a, b, c); });
  return added;
}
bool hasMovingNodes(const GpuScene& scene) {
  const std::vector<Node>& nodes = scene.scene().nodes;
  return std::any_of(nodes.begin(), nodes.end(), [](const Node& n) { return n.dynamic && n.mesh >= 0; });
}

// The directional level 0's bricks, again when the voxels' bricks changed; its pool keeps its size while they fit
// (its contents are made again with every mipmap build).
void updateDirectionalBricks(VoxelVolume& v, const GpuScene& scene) {
  if (v.directionalBricks.bricksPerSide != 0 && v.directionalFrom == v.bricks.version) return;
  const BrickMap& previous = v.directionalBricks;
  BrickMap next = coarserBricks(v.bricks, 0);
  uint32_t room = next.count + (hasMovingNodes(scene) ? next.count / 4 : 0);
  if (previous.bricksPerSide == next.bricksPerSide && previous.capacity() >= next.count) room = previous.capacity();
  layoutBricks(next, room, LUCENT_DIRECTIONAL_CELL);
  next.version = previous.version + 1;
  v.directionalBricks = std::move(next);
  v.directionalFrom = v.bricks.version;
}
}  // namespace

void updateVoxelBricks(VoxelVolume& v, const GpuScene& scene, const Settings& settings) {
  if (v.storage != LUCENT_STORAGE_BRICKS) {
    v.bricks = BrickMap{};
    v.directionalBricks = BrickMap{};
    return;
  }
  BrickMap& map = v.bricks;
  float margin = brickMargin(v, settings);
  if (map.bricksPerSide == v.resolution / LUCENT_BRICK_SIZE && map.volumeMin == v.min && map.voxelSize == v.voxelSize &&
      map.margin == margin) {
    updateDirectionalBricks(v, scene);
    return;
  }
  uint64_t version = map.version;
  map = makeBrickMap(v.resolution, v.min, v.voxelSize, margin);
  for (const DrawItem& draw : scene.draws()) markDraw(map, scene, draw);
  // Nodes that move take bricks they did not have: a quarter more room spares most moves the pool's rebuilding.
  layoutBricks(map, map.count + (hasMovingNodes(scene) ? map.count / 4 : 0));
  map.version = version + 1;
  updateDirectionalBricks(v, scene);
}

bool markMovedBricks(VoxelVolume& v, const GpuScene& scene, int node) {
  if (v.storage != LUCENT_STORAGE_BRICKS || v.bricks.bricksPerSide == 0) return false;  // laid out at the next frame
  uint32_t added = 0;
  for (const DrawItem& draw : scene.draws())
    if (draw.node == node) added += markDraw(v.bricks, scene, draw);
  bool grew = added != 0 && appendBricks(v.bricks);
  updateDirectionalBricks(v, scene);
  return grew;
}

ResourceDesc voxelVolumeDesc(const VoxelVolume& v, const char* what, GLenum format, const char* formatName) {
  if (v.storage != LUCENT_STORAGE_BRICKS)
    return texture3D(fmt::format("voxel {} {}^3 ({})", what, v.resolution, formatName), format, v.resolution);
  glm::ivec3 extent = v.bricks.poolBricks * LUCENT_BRICK_SIZE;
  ResourceDesc d =
      texture3D(fmt::format("voxel {} pool {} bricks ({})", what, v.bricks.capacity(), formatName), format, 1);
  d.texture.width = extent.x, d.texture.height = extent.y, d.texture.depth = extent.z;
  d.clear = true;  // bricks placed later (a node moved into them) read as empty until voxelized
  return d;
}

void bindVoxelBricks(const Frame& frame) {
  const FrameResources& r = frame.resources;
  bool bricks = r.has(Res::voxelBricks);
  glBindTextureUnit(LUCENT_TEX_VOXEL_BRICKS, bricks ? r.texture(Res::voxelBricks).get() : frame.voxels->dummy.get());
  glBindSampler(LUCENT_TEX_VOXEL_BRICKS, frame.voxels->nearest.get());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_BRICK_LIST,
                   bricks ? r.buffer(Res::voxelBrickList).get() : frame.voxels->noBrickList.get());
}

void dispatchVoxels(const VoxelVolume& v) {
  if (v.storage != LUCENT_STORAGE_BRICKS) {
    GLuint g = voxelGroups(v.resolution);
    glDispatchCompute(g, g, g);
    return;
  }
  uint64_t groups = static_cast<uint64_t>(v.bricks.capacity()) * LUCENT_BRICK_GROUPS;
  auto x = static_cast<GLuint>(std::min<uint64_t>(groups, 65535u));
  glDispatchCompute(x, static_cast<GLuint>((groups + x - 1) / x), 1);
}

Res traceRadiance(const Settings& settings) {
  return settings.voxel.mipFilter != MipFilter::none ? Res::voxelFiltered : Res::voxelRadiance;
}

bool tracedRadianceInBricks(const VoxelVolume& v, const Settings& settings) {
  return v.storage == LUCENT_STORAGE_BRICKS && settings.voxel.mipFilter == MipFilter::none;
}

void bindVoxelTextures(const Frame& frame) {
  const VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  bindVoxelBricks(frame);
  frame.scene.bindEnvironment();  // what cones that leave the volume see
  // Level 0's pools and their page table (bricks), or the dense volumes again and the dummy (unread).
  bool pools = r.has(Res::voxelDirectionalPool);
  GLuint poolTextures[6], poolSamplers[6];
  for (int d = 0; d < 6; ++d) {
    poolTextures[d] = r.texture(pools ? Res::voxelDirectionalPool : Res::voxelDirectional, d).get();
    poolSamplers[d] = v.trilinear.get();
  }
  glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL_POOL, 6, poolTextures);
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL_POOL, 6, poolSamplers);
  glBindTextureUnit(LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS,
                    pools ? r.texture(Res::voxelDirectionalBricks).get() : v.dummy.get());
  glBindSampler(LUCENT_TEX_VOXEL_DIRECTIONAL_BRICKS, v.nearest.get());
  glBindTextureUnit(LUCENT_TEX_VOXEL_RADIANCE, r.texture(traceRadiance(frame.settings)).get());
  glBindSampler(LUCENT_TEX_VOXEL_RADIANCE, v.trilinear.get());
  GLuint textures[6], samplers[6];
  for (int d = 0; d < 6; ++d) {
    textures[d] = r.texture(Res::voxelDirectional, d).get();
    samplers[d] = v.trilinear.get();
  }
  glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, textures);
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, samplers);
  glBindTextureUnit(LUCENT_TEX_VOXEL_WALLS,
                    r.has(Res::voxelWallFlags) ? r.texture(Res::voxelWallFlags).get() : v.dummy.get());
  glBindSampler(LUCENT_TEX_VOXEL_WALLS, v.nearest.get());
}

}  // namespace lucent
