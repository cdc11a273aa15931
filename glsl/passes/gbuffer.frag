#version 450 core
// G-buffer pass, fragment stage: samples the five glTF material textures and writes the thin G-buffer
// (formats and bytes per pixel in engine/render/passes/gbuffer_pass.h). Alpha-masked materials discard here.
#include "lib/common.glsl"
#include "lib/packing.glsl"

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = LUCENT_TEX_METALLIC_ROUGHNESS) uniform sampler2D metallicRoughnessTexture;
layout(binding = LUCENT_TEX_NORMAL) uniform sampler2D normalTexture;
layout(binding = LUCENT_TEX_OCCLUSION) uniform sampler2D occlusionTexture;
layout(binding = LUCENT_TEX_EMISSIVE) uniform sampler2D emissiveTexture;

layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;

in VertexOut {
  vec3 normal;
  vec4 tangent;
  vec2 texcoord;
} vin;

layout(location = 0) out vec4 outAlbedo;    // rgb base colour (sRGB-encoded storage), a occlusion
layout(location = 1) out vec4 outNormal;    // xy octahedral normal, z roughness, w metallic
layout(location = 2) out vec3 outEmissive;  // emitted radiance

void main() {
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  vec4 baseColor = material.baseColorFactor * texture(baseColorTexture, vin.texcoord);
  if (material.flags.x == LUCENT_ALPHA_MASK && baseColor.a < material.emissive.w) discard;

  vec3 N = normalize(vin.normal);
  // Normal mapping only where the material has a normal texture: 8-bit "flat" (128, 128, 255) is not exactly flat.
  if ((material.flags.z & (1u << 2)) != 0u) {
    vec3 T = vin.tangent.xyz - N * dot(N, vin.tangent.xyz);
    float tangentLength = length(T);
    T = tangentLength > 1e-8 ? T / tangentLength : vec3(0.0);
    vec3 B = cross(N, T) * vin.tangent.w;
    vec3 tangentNormal = texture(normalTexture, vin.texcoord).xyz * 2.0 - 1.0;
    tangentNormal.xy *= material.params.z;
    vec3 mapped = T * tangentNormal.x + B * tangentNormal.y + N * tangentNormal.z;
    N = dot(mapped, mapped) > 1e-12 ? normalize(mapped) : N;
  }
  if (!gl_FrontFacing) N = -N;  // only double-sided materials reach here with back faces

  vec4 mr = texture(metallicRoughnessTexture, vin.texcoord);  // glTF: roughness in G, metallic in B
  float roughness = clamp(material.params.y * mr.g, 0.0, 1.0);
  float metallic = clamp(material.params.x * mr.b, 0.0, 1.0);
  float occlusion = 1.0 + material.params.w * (texture(occlusionTexture, vin.texcoord).r - 1.0);

  outAlbedo = vec4(baseColor.rgb, occlusion);
  outNormal = vec4(encodeOctahedral(N), roughness, metallic);
  outEmissive = material.emissive.rgb * texture(emissiveTexture, vin.texcoord).rgb;
}
