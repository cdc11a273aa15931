#include "voxel/inject_pass.h"

#include "glsl/shared/bindings.h"

namespace lucent {

InjectPass::InjectPass()
    : scatter_("inject scatter", {"passes/inject_scatter.comp"}),
      shade_("inject shade", {"passes/inject_shade.comp"}) {}

void InjectPass::execute(Frame& frame) {
  VoxelVolume& v = *frame.voxels;
  GLuint groups = (static_cast<GLuint>(v.resolution) + LUCENT_VOXEL_GROUP - 1) / LUCENT_VOXEL_GROUP;
  glBindImageTexture(LUCENT_IMG_VOXEL_ALBEDO, v.albedo.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_NORMAL, v.normal.get(), 0, GL_TRUE, 0, GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_EMISSION, v.emission ? v.emission.get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_ONLY, GL_R32UI);
  glBindImageTexture(LUCENT_IMG_VOXEL_VISIBILITY, v.visibility ? v.visibility.get() : v.dummy.get(), 0, GL_TRUE, 0,
                     GL_READ_WRITE, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_VOXEL_STATS, v.stats.get());
  const ShadowMaps& shadows = frame.shadows;
  bool haveShadows = frame.settings.shadow.enabled && shadows.depth;

  if (v.injection == InjectionMethod::shadowMapScatter && v.visibility) {
    const GLuint zero = 0;
    glClearTexImage(v.visibility.get(), 0, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    if (haveShadows) {
      glBindTextureUnit(LUCENT_TEX_VOXEL_SOURCE, shadows.depth.get());
      glBindSampler(LUCENT_TEX_VOXEL_SOURCE, 0);  // raw depth values, no comparison
      scatter_.use();
      GLuint texelGroups = (static_cast<GLuint>(shadows.resolution) + LUCENT_SCATTER_GROUP - 1) / LUCENT_SCATTER_GROUP;
      // Each shadowed light's layers, its bit = its rank among shadowed lights (inject_shade.comp counts the same).
      GLuint bit = 0;
      for (size_t layer = 0; layer < shadows.views.size(); bit++) {
        int layersOfLight = shadows.layersPerLight[bit];
        for (int face = 0; face < layersOfLight; ++face, ++layer) {
          if (bit >= LUCENT_VOXEL_MAX_SCATTER_LIGHTS) continue;
          glProgramUniform1i(scatter_.get(), 0, static_cast<GLint>(layer));
          glProgramUniform1ui(scatter_.get(), 1, bit);
          glDispatchCompute(texelGroups, texelGroups, 1);
        }
      }
      glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
  }
  glBindImageTexture(LUCENT_IMG_VOXEL_RADIANCE, v.radiance.get(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  shade_.use();
  glDispatchCompute(groups, groups, groups);
  glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  ++v.counters.injections;
}

}  // namespace lucent
