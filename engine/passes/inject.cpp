#include "passes/inject.h"

#include "glsl/shared/bindings.h"
#include "render/frame_graph.h"
#include "render/lights.h"
#include "voxel/voxel_volume.h"

namespace lucent {

std::vector<gl::ProgramDesc> InjectPass::programs() const {
  return {{"inject scatter", {"passes/inject_scatter.comp"}, {}}, {"inject shade", {"passes/inject_shade.comp"}, {}}};
}

InjectPass::InjectPass() : scatter_(programs()[0]), shade_(programs()[1]) {}

void InjectPass::declare(PassBuilder& b, const Frame& frame) const {
  const VoxelVolume& v = *frame.voxels;
  bool scatter = frame.settings.voxel.injection == InjectionMethod::shadowMapScatter;
  b.read(Res::voxelAlbedo);
  b.read(Res::voxelNormal);
  if (v.hasEmission) b.read(Res::voxelEmission);
  if (hasShadowMaps(frame)) b.read(Res::shadowMaps);
  b.read(Res::lights);
  b.create(Res::voxelRadiance, voxelVolumeDesc(v, "radiance", GL_RGBA16F, "RGBA16F"));
  if (scatter) b.create(Res::voxelVisibility, voxelVolumeDesc(v, "visibility", GL_R32UI, "r32ui"));
  // With feedback the stored bounce light goes back in (the bounce pass keeps it; it runs after, so this reads
  // what it kept last frame).
  if (frame.settings.voxel.feedback) b.read(Res::voxelBounce);
  b.setting(frame.settings.voxel.feedback);
  b.setting(frame.settings.voxel.injection);
  b.setting(frame.settings.shadow.enabled);
}

void InjectPass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  const FrameResources& r = frame.resources;
  bool scatter = frame.settings.voxel.injection == InjectionMethod::shadowMapScatter;
  GLuint visibility = scatter ? r.texture(Res::voxelVisibility).get() : v.dummy.get();
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, r.texture(Res::voxelAlbedo).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, r.texture(Res::voxelNormal).get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION,
                     r.has(Res::voxelEmission) ? r.texture(Res::voxelEmission).get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_VISIBILITY, visibility, 0, GL_TRUE, 0, GL_READ_WRITE, GL_R32UI);
  // Without feedback the shader reads no bounce light; the 32-bit dummy stands in (same texel size).
  GLuint bounce = frame.settings.voxel.feedback ? r.texture(Res::voxelBounce).get() : v.dummy.get();
  glBindImageTexture(LUCENT_IMG_VOXEL_BOUNCE, bounce, 0, GL_TRUE, 0, GL_READ_ONLY, GL_R11F_G11F_B10F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_STATS, v.stats.get());
  bindVoxelBricks(frame);
  bindShadowMaps(frame);
  const ShadowViews& shadows = frame.shadows;
  bool haveShadows = frame.settings.shadow.enabled && r.has(Res::shadowMaps);

  if (scatter) {
    const GLuint zero = 0;
    glClearTexImage(visibility, 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    if (haveShadows) {
      glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, r.texture(Res::shadowMaps).get());
      glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);  // raw depth values, no comparison
      scatter_.use();
      GLuint texelGroups = (static_cast<GLuint>(shadows.resolution) + LUCENT_SCATTER_GROUP - 1) / LUCENT_SCATTER_GROUP;
      // Each shadowed light's layers, its bit = its rank among shadowed lights (inject_shade.comp counts the same).
      GLuint bit = 0;
      for (size_t layer = 0; layer < shadows.views.size(); bit++) {
        int layersOfLight = shadows.layersPerLight[bit];
        for (int face = 0; face < layersOfLight; ++face, ++layer) {
          if (bit >= LUCENT_VOXEL_MAX_SCATTER_LIGHTS) continue;
          glProgramUniform1i(scatter_.get(), LUCENT_LOC_SCATTER_LAYER, static_cast<GLint>(layer));
          glProgramUniform1ui(scatter_.get(), LUCENT_LOC_SCATTER_LIGHT_BIT, bit);
          glDispatchCompute(texelGroups, texelGroups, 1);
        }
      }
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
  }
  glBindImageTexture(LUCENT_IMG_VOXEL_RADIANCE, r.texture(Res::voxelRadiance).get(), 0, GL_TRUE, 0, GL_WRITE_ONLY,
                     GL_RGBA16F);
  shade_.use();
  dispatchVoxels(v);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  ++v.counters.injections;
}

}  // namespace lucent
