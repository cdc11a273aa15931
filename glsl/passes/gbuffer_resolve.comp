#version 450 core
// Visibility G-buffer (render.gbuffer = visibility): resolves the G-buffer of one material's pixels (a work group per
// 8x8 tile of the list material_bins.comp made; each invocation one pixel, which it leaves alone unless it shows
// this dispatch's material, bound on the LUCENT_TEX_* material units) from the
// visibility buffer's draw and triangle: the pixel's camera ray meets the triangle's plane, the hit's barycentrics
// interpolate what gbuffer.vert would have (world normal and tangent, texcoord), and the rays through the next pixel
// right and up give the texcoord's screen derivatives for the texture lookups, the pixel-to-pixel differences a
// rasterizer's quads take. Then the same material evaluation and G-buffer encoding as gbuffer.frag.
#define LUCENT_MATERIAL_GRADIENTS
#include "lib/common.glsl"
#include "lib/packing.glsl"
#include "lib/material.glsl"
#include "lib/visibility.glsl"
#include "lib/texcoord1.glsl"
#include "lib/vertex_color.glsl"

layout(local_size_x = LUCENT_BIN_GROUP, local_size_y = LUCENT_BIN_GROUP) in;

layout(std430, binding = LUCENT_SSBO_MATERIAL_BINS) readonly buffer BinBlock { MaterialBin bins[]; };
layout(std430, binding = LUCENT_SSBO_MATERIAL_TILES) readonly buffer TileBlock { uint tileList[]; };  // tile x | y << 16
// The scene's vertices (engine/scene/scene.h Vertex: position, normal, tangent, texcoord; 12 floats) and indices.
layout(std430, binding = LUCENT_SSBO_SCENE_VERTICES) readonly buffer VertexBlock { float vertexData[]; };
layout(std430, binding = LUCENT_SSBO_SCENE_INDICES) readonly buffer IndexBlock { uint indexData[]; };
layout(binding = LUCENT_TEX_VISIBILITY) uniform usampler2D visibility;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_IMG_GBUFFER_ALBEDO, rgba8) uniform writeonly image2D albedoImage;  // sRGB-encoded by hand
layout(binding = LUCENT_IMG_GBUFFER_NORMAL, rgba16) uniform writeonly image2D normalImage;
layout(binding = LUCENT_IMG_GBUFFER_EMISSIVE, r11f_g11f_b10f) uniform writeonly image2D emissiveImage;
layout(location = LUCENT_LOC_MATERIAL_INDEX) uniform uint materialIndex;

// The camera ray through a point of the screen (window coordinates in pixels): origin on the near plane, direction
// towards reversed depth 0.5 (finite for an infinite far plane too).
void cameraRay(vec2 window, out vec3 origin, out vec3 direction) {
  vec2 ndc = window * frame.viewport.zw * 2.0 - 1.0;
  vec4 near = frame.inverseViewProjection * vec4(ndc, 1.0, 1.0);
  vec4 mid = frame.inverseViewProjection * vec4(ndc, 0.5, 1.0);
  origin = near.xyz / near.w;
  direction = mid.xyz / mid.w - origin;
}

// Barycentrics (of corners 1 and 2) where the ray through `window` meets the plane of the triangle (p0, e1, e2),
// all relative to p0, which keeps the arithmetic small in large scenes.
vec2 planeBarycentrics(vec2 window, vec3 p0, vec3 e1, vec3 e2, vec3 n) {
  vec3 origin, direction;
  cameraRay(window, origin, direction);
  float along = dot(n, direction);
  float t = abs(along) > 1e-30 ? dot(n, p0 - origin) / along : 0.0;  // grazing: the nearest finite answer
  vec3 q = origin + direction * t - p0;
  float nn = max(dot(n, n), 1e-38);
  return vec2(dot(cross(q, e2), n), dot(cross(e1, q), n)) / nn;
}

vec3 vertexVec3(uint base, uint offset) {
  return vec3(vertexData[base + offset], vertexData[base + offset + 1u], vertexData[base + offset + 2u]);
}

void main() {
  MaterialBin bin = bins[materialIndex];
  uint entry = gl_WorkGroupID.y * LUCENT_RESOLVE_ROW + gl_WorkGroupID.x;
  if (entry >= bin.counts.x) return;  // the last row's spare groups
  uint tile = tileList[bin.counts.y + entry];
  ivec2 pixel = ivec2(tile & 0xffffu, tile >> 16u) * LUCENT_BIN_GROUP + ivec2(gl_LocalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  bool surface = pixel.x < size.x && pixel.y < size.y && texelFetch(gbufferDepth, pixel, 0).r > 0.0;
  uvec2 vis = surface ? decodeVisibility(texelFetch(visibility, pixel, 0).xy) : uvec2(1u, 0u);
  GpuDraw draw = draws[vis.x - 1u];
  bool mine = surface && draw.indices.x == materialIndex;  // else another material's dispatch resolves the pixel
  GpuMaterial material = materials[materialIndex];

  // Every invocation of the tile evaluates the material, as a rasterizer's helper invocations do, and only those of
  // this material store: llvmpipe filters a SIMD vector's lanes together, and a lane that left early feeds the
  // others undefined derivatives. Sky lanes take a degenerate surface (texcoord 0, no derivatives).
  vec4 texcoord = vec4(0.0);  // xy TEXCOORD_0, zw TEXCOORD_1
  materialUvDx = materialUvDy = vec4(0.0);
  vec3 N = vec3(0.0, 0.0, 1.0);
  vec4 T = vec4(1.0, 0.0, 0.0, 1.0);
  vec4 color = vec4(1.0);
  bool frontFacing = true;
  if (surface) {
    vec3 world[3], normal[3];
    vec4 tangent[3];
    vec4 uv[3];
    vec4 colors[3];
    for (int k = 0; k < 3; ++k) {
      uint vertex = indexData[draw.indices.y + 3u * vis.y + uint(k)] + draw.indices.z;
      uint base = vertex * 12u;
      colors[k] = sceneHasColors() ? 1.0 - vertexColor(vertex) : vec4(0.0);  // lib/vertex_color.glsl: 1 - colour
      vec4 w = draw.model * vec4(vertexVec3(base, 0u), 1.0);  // gbuffer.vert's expressions
      world[k] = w.xyz / w.w;
      normal[k] = mat3(draw.normalMatrix) * vertexVec3(base, 3u);
      tangent[k] = vec4(mat3(draw.model) * vertexVec3(base, 6u), vertexData[base + 9u]);
      uv[k] = vec4(vertexData[base + 10u], vertexData[base + 11u], texcoord1(vertex));
    }
    vec3 e1 = world[1] - world[0], e2 = world[2] - world[0];
    vec3 n = cross(e1, e2);
    vec2 centre = vec2(pixel) + 0.5;
    vec2 b = planeBarycentrics(centre, world[0], e1, e2, n);
    vec2 bx = planeBarycentrics(centre + vec2(1.0, 0.0), world[0], e1, e2, n);
    vec2 by = planeBarycentrics(centre + vec2(0.0, 1.0), world[0], e1, e2, n);
    vec3 weights = vec3(1.0 - b.x - b.y, b);
    texcoord = uv[0] * weights.x + uv[1] * weights.y + uv[2] * weights.z;
    materialUvDx = (uv[1] - uv[0]) * (bx.x - b.x) + (uv[2] - uv[0]) * (bx.y - b.y);
    materialUvDy = (uv[1] - uv[0]) * (by.x - b.x) + (uv[2] - uv[0]) * (by.y - b.y);
    N = normal[0] * weights.x + normal[1] * weights.y + normal[2] * weights.z;
    T = tangent[0] * weights.x + tangent[1] * weights.y + tangent[2] * weights.z;
    color = 1.0 - (colors[0] * weights.x + colors[1] * weights.y + colors[2] * weights.z);
    // The rasterizer's gl_FrontFacing: counter-clockwise in window space, i.e. the winding's normal facing the eye.
    vec3 toEye = frame.cameraPosition.w > 0.0 ? -frame.cameraPosition.xyz : frame.cameraPosition.xyz - world[0];
    frontFacing = dot(n, toEye) > 0.0;
  }

  MaterialSample m = sampleMaterial(material, N, T, texcoord, color, frontFacing);
  if (!mine) return;
  vec3 srgb = mix(12.92 * m.baseColor.rgb, 1.055 * pow(m.baseColor.rgb, vec3(1.0 / 2.4)) - 0.055,
                  greaterThan(m.baseColor.rgb, vec3(0.0031308)));
  imageStore(albedoImage, pixel, vec4(srgb, m.occlusion));
  imageStore(normalImage, pixel, vec4(encodeOctahedral(m.N), m.roughness, m.metallic));
  imageStore(emissiveImage, pixel, vec4(m.emissive, 0.0));
}
