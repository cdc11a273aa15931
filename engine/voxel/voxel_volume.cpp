#include "voxel/voxel_volume.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "glsl/shared/bindings.h"
#include "platform/gl_info.h"

namespace lucent {

VoxelVolume createVoxelVolume(const Scene& scene, const VoxelSettings& settings) {
  VoxelVolume v;
  v.resolution = settings.resolution;
  glm::vec3 center;
  if (settings.volumeSize > 0.0f) {
    v.size = settings.volumeSize;
    center = settings.volumeCenter;
  } else {
    Bounds bounds = scene.bounds;
    if (bounds.empty()) bounds.extend(glm::vec3(-0.5f)), bounds.extend(glm::vec3(0.5f));
    glm::vec3 extent = bounds.extent();
    float side = std::max({extent.x, extent.y, extent.z, 1e-3f});
    v.size = side * (1.0f + 2.0f / static_cast<float>(v.resolution));  // a voxel of margin on each side
    center = bounds.center();
  }
  v.voxelSize = v.size / static_cast<float>(v.resolution);
  v.min = center - glm::vec3(0.5f * v.size);

  bool hardware = hasExtension("GL_NV_conservative_raster");
  switch (settings.conservative) {
    case ConservativeMode::automatic:
      v.conservativeMode = hardware ? LUCENT_CONSERVATIVE_HARDWARE : LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
      break;
    case ConservativeMode::hardware:
      if (!hardware) fail("voxel.conservative = hardware needs GL_NV_conservative_raster, which this GL lacks");
      v.conservativeMode = LUCENT_CONSERVATIVE_HARDWARE;
      break;
    case ConservativeMode::geometryShader:
      v.conservativeMode = LUCENT_CONSERVATIVE_GEOMETRY_SHADER;
      break;
    case ConservativeMode::off:
      v.conservativeMode = LUCENT_CONSERVATIVE_OFF;
      break;
  }
  v.injection = settings.injection;
  v.mipFilter = settings.mipFilter;

  for (const Material& m : scene.materials)
    if (m.emits())
      v.emissionScale = std::max(
          v.emissionScale, m.emissiveStrength * std::max({m.emissiveFactor.x, m.emissiveFactor.y, m.emissiveFactor.z}));
  v.hasEmission =
      std::any_of(scene.materials.begin(), scene.materials.end(), [](const Material& m) { return m.emits(); });

  int r = v.resolution;
  auto volume = [&](const char* name, GLenum format, int res, int levels) {
    return gl::Texture(fmt::format("voxel {} {}^3", name, res), {GL_TEXTURE_3D, format, res, res, res, levels});
  };
  v.albedo = volume("albedo", GL_R32UI, r, 1);
  v.normal = volume("normal", GL_R32UI, r, 1);
  if (v.hasEmission) v.emission = volume("emission", GL_R32UI, r, 1);
  if (v.injection == InjectionMethod::shadowMapScatter) v.visibility = volume("visibility", GL_R32UI, r, 1);
  v.radiance = volume("radiance", GL_RGBA16F, r, 1);
  if (v.mipFilter != MipFilter::none) v.filtered = volume("filtered radiance", GL_RGBA16F, r, 1);
  v.directionalLevels = gl::mipLevelCount(r / 2, r / 2, r / 2);
  const char* names[6] = {"+X", "-X", "+Y", "-Y", "+Z", "-Z"};
  for (int d = 0; d < 6; ++d)
    v.directional[static_cast<size_t>(d)] =
        gl::Texture(fmt::format("voxel directional {} {}^3", names[d], r / 2),
                    {GL_TEXTURE_3D, GL_RGBA16F, r / 2, r / 2, r / 2, v.directionalLevels});
  if (settings.thinWalls) {
    v.walls = gl::Texture(fmt::format("voxel walls {}^3", r / 2),
                          {GL_TEXTURE_3D, GL_RG32UI, r / 2, r / 2, r / 2, v.directionalLevels});
    v.wallFlags = gl::Texture(fmt::format("voxel wall flags {}^3", r / 2),
                              {GL_TEXTURE_3D, GL_RG32UI, r / 2, r / 2, r / 2, v.directionalLevels});
  }
  v.dummy = volume("absent", GL_R32UI, 1, 1);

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
  return v;
}

void bindVoxelTextures(const VoxelVolume& v) {
  glBindTextureUnit(LUCENT_TEX_VOXEL_RADIANCE, v.traceRadiance().get());
  glBindSampler(LUCENT_TEX_VOXEL_RADIANCE, v.trilinear.get());
  GLuint textures[6], samplers[6];
  for (int d = 0; d < 6; ++d) {
    textures[d] = v.directional[static_cast<size_t>(d)].get();
    samplers[d] = v.trilinear.get();
  }
  glBindTextures(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, textures);
  glBindSamplers(LUCENT_TEX_VOXEL_DIRECTIONAL, 6, samplers);
  glBindTextureUnit(LUCENT_TEX_VOXEL_WALLS, v.wallFlags ? v.wallFlags.get() : v.dummy.get());
  glBindSampler(LUCENT_TEX_VOXEL_WALLS, v.nearest.get());
}

bool voxelVolumeChanged(const VoxelSettings& a, const VoxelSettings& b) {
  return a.enabled != b.enabled || a.resolution != b.resolution || a.volumeSize != b.volumeSize ||
         a.exactCoverage != b.exactCoverage || a.volumeCenter != b.volumeCenter || a.conservative != b.conservative ||
         a.injection != b.injection || a.mipFilter != b.mipFilter || a.voxelizer != b.voxelizer ||
         a.thinWalls != b.thinWalls;
}

std::vector<std::pair<std::string, size_t>> VoxelVolume::memory() const {
  std::vector<std::pair<std::string, size_t>> out;
  out.emplace_back(fmt::format("voxel albedo {}^3 (r32ui)", resolution), albedo.bytes());
  out.emplace_back(fmt::format("voxel normal {}^3 (r32ui)", resolution), normal.bytes());
  if (emission) out.emplace_back(fmt::format("voxel emission {}^3 (r32ui)", resolution), emission.bytes());
  if (visibility) out.emplace_back(fmt::format("voxel visibility {}^3 (r32ui)", resolution), visibility.bytes());
  out.emplace_back(fmt::format("voxel radiance {}^3 (RGBA16F)", resolution), radiance.bytes());
  if (filtered) out.emplace_back(fmt::format("voxel filtered radiance {}^3", resolution), filtered.bytes());
  size_t directionalBytes = 0;
  for (const gl::Texture& t : directional) directionalBytes += t.bytes();
  out.emplace_back(fmt::format("voxel directional 6 x {}^3 + mips", resolution / 2), directionalBytes);
  if (walls) out.emplace_back(fmt::format("voxel walls {}^3 + mips (RG32UI)", resolution / 2), walls.bytes());
  if (wallFlags)
    out.emplace_back(fmt::format("voxel wall flags {}^3 + mips (RG32UI)", resolution / 2), wallFlags.bytes());
  if (largeTriangles) out.emplace_back("compute voxelizer: large-triangle list", largeTriangles.bytes());
  return out;
}

}  // namespace lucent
