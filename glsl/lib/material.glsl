// The glTF metallic-roughness material at a surface point: the five textures times their factors, normal mapping,
// and the two-sided normal flip. Shared by the G-buffer pass, forward shading and (with LUCENT_MATERIAL_GRADIENTS:
// compute has no implicit derivatives) the visibility G-buffer's resolve, which sets materialUvDx/Dy, the texcoord's
// change to the next pixel right and up, before sampling.
#pragma once

// Each slot reads at its own KHR_texture_transform (materialUv, lib/common.glsl); `material` is the sampled material.
#ifdef LUCENT_MATERIAL_GRADIENTS
vec4 materialUvDx, materialUvDy;  // both texcoord sets, as the texcoord (lib/common.glsl)
#define LUCENT_MATERIAL_TEXTURE(tex, slot, uv)                                                          \
  textureGrad(tex, materialUv(material, slot, uv), materialUvDelta(material, slot, materialUvDx), \
              materialUvDelta(material, slot, materialUvDy))
#else
#define LUCENT_MATERIAL_TEXTURE(tex, slot, uv) texture(tex, materialUv(material, slot, uv))
#endif

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = LUCENT_TEX_METALLIC_ROUGHNESS) uniform sampler2D metallicRoughnessTexture;
layout(binding = LUCENT_TEX_NORMAL) uniform sampler2D normalTexture;
layout(binding = LUCENT_TEX_OCCLUSION) uniform sampler2D occlusionTexture;
layout(binding = LUCENT_TEX_EMISSIVE) uniform sampler2D emissiveTexture;

struct MaterialSample {
  vec4 baseColor;  // linear rgb, alpha
  vec3 N;          // shading normal, facing the viewer's side for double-sided back faces
  float roughness, metallic, occlusion;
  vec3 emissive;   // emitted radiance
};

// texcoord: xy TEXCOORD_0, zw TEXCOORD_1 (each slot reads its set). vertexColor: COLOR_0 (white where the mesh has none), which multiplies the base colour as glTF defines it.
MaterialSample sampleMaterial(GpuMaterial material, vec3 normal, vec4 tangent, vec4 texcoord, vec4 vertexColor,
                              bool frontFacing) {
  MaterialSample m;
  m.baseColor = vertexColor * material.baseColorFactor * LUCENT_MATERIAL_TEXTURE(baseColorTexture, LUCENT_TEX_BASE_COLOR, texcoord);
  vec3 N = normalize(normal);
  // Normal mapping only where the material has a normal texture: 8-bit "flat" (128, 128, 255) is not exactly flat.
  if ((material.flags.z & (1u << 2)) != 0u) {
    vec3 T = tangent.xyz - N * dot(N, tangent.xyz);
    float tangentLength = length(T);
    T = tangentLength > 1e-8 ? T / tangentLength : vec3(0.0);
    vec3 B = cross(N, T) * tangent.w;
    vec3 tangentNormal = LUCENT_MATERIAL_TEXTURE(normalTexture, LUCENT_TEX_NORMAL, texcoord).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.params.z;
    vec3 mapped = T * tangentNormal.x + B * tangentNormal.y + N * tangentNormal.z;
    N = dot(mapped, mapped) > 1e-12 ? normalize(mapped) : N;
  }
  m.N = frontFacing ? N : -N;  // only double-sided materials reach here with back faces
  vec4 mr = LUCENT_MATERIAL_TEXTURE(metallicRoughnessTexture, LUCENT_TEX_METALLIC_ROUGHNESS, texcoord);  // glTF: roughness in G, metallic in B
  m.roughness = clamp(material.params.y * mr.g, 0.0, 1.0);
  m.metallic = clamp(material.params.x * mr.b, 0.0, 1.0);
  m.occlusion = 1.0 + material.params.w * (LUCENT_MATERIAL_TEXTURE(occlusionTexture, LUCENT_TEX_OCCLUSION, texcoord).r - 1.0);
  m.emissive = material.emissive.rgb * LUCENT_MATERIAL_TEXTURE(emissiveTexture, LUCENT_TEX_EMISSIVE, texcoord).rgb;
  return m;
}
