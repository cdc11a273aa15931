#version 450 core
// Voxelization in a compute shader (voxel.voxelizer = compute), two dispatches per draw: the rasterizer path's result
// with exact coverage, for GPUs whose raster and fragment stages are a small part of the chip (the H100 and H200 run
// the same per-pixel arithmetic 34x slower in a fragment shader than in compute: ../shared/docs/GPU.md). Each
// triangle is projected along its dominant axis; every voxel column under its projection's bounding box is a
// candidate, and in each column the layers its plane crosses within the column are tested with the exact
// triangle/voxel overlap test and written with the same compare-and-swap moving average (lib/voxel_atomics.glsl).
// A voxel's attributes come from the point of the triangle nearest the voxel's centre (barycentrics clamped to the
// triangle), its textures from the level whose texel matches a voxel (what the rasterizer's derivatives pick).
// Work: 64 triangles a work group bound their candidates once each and share them out evenly (a prefix sum in
// shared memory, as light_grid_assign.comp does for lights); a triangle of more than LARGE_TRIANGLE_COLUMNS columns
// is listed and gets a work group of its own (LUCENT_VOXELIZE_LARGE, an indirect dispatch). Each draw lists its
// large triangles in a region of its own, so no draw waits for another: every draw's first pass is dispatched back
// to back, then (after one barrier) every draw's large-triangle pass. Every loop stays far below llvmpipe's limit
// of 65,535 iterations per invocation.
#include "lib/common.glsl"
#include "lib/voxel_atomics.glsl"
#include "lib/voxel_coverage.glsl"
#include "lib/texcoord1.glsl"
#include "lib/vertex_color.glsl"

#ifdef LUCENT_VOXELIZE_LARGE
layout(local_size_x = LUCENT_VOXELIZE_LARGE_GROUP) in;
#else
layout(local_size_x = LUCENT_VOXELIZE_GROUP) in;
#if LUCENT_VOXELIZE_GROUP != 64
#error "lib/group_runs.glsl shares work among 64 invocations"
#endif
#endif
const uint LARGE_TRIANGLE_COLUMNS = 256u;

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = LUCENT_TEX_EMISSIVE) uniform sampler2D emissiveTexture;
layout(binding = LUCENT_IMG_VOXEL_ALBEDO, r32ui) uniform coherent volatile uimage3D voxelAlbedo;
layout(binding = LUCENT_IMG_VOXEL_NORMAL, r32ui) uniform coherent volatile uimage3D voxelNormal;
layout(binding = LUCENT_IMG_VOXEL_EMISSION, r32ui) uniform coherent volatile uimage3D voxelEmission;
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_VOXEL_REGION_MIN) uniform ivec3 regionMin;
layout(location = LUCENT_LOC_VOXEL_REGION_MAX) uniform ivec3 regionMax;
layout(location = LUCENT_LOC_VOXEL_TRIANGLES) uniform uvec3 triangles;  // first index, triangle count, base vertex
layout(location = LUCENT_LOC_VOXEL_LARGE_REGION) uniform uvec2 largeRegion;  // the draw's header, its list's start

// The scene's vertices (engine/scene/scene.h Vertex: position, normal, tangent, texcoord; 12 floats) and indices.
layout(std430, binding = LUCENT_SSBO_SCENE_VERTICES) readonly buffer VertexBlock { float vertexData[]; };
layout(std430, binding = LUCENT_SSBO_SCENE_INDICES) readonly buffer IndexBlock { uint indexData[]; };
// Large triangles: per draw, the indirect dispatch of their pass (xyz: work groups, w: how many) in header
// largeRegion.x, and their indices from largeRegion.y on (room for all the draw's triangles).
layout(std430, binding = LUCENT_SSBO_VOXEL_LARGE_TRIANGLES) buffer LargeTriangleBlock { uint largeData[]; };

LUCENT_DEFINE_VOXEL_AVERAGE(averageEmission, mergeEmission, voxelEmission)
LUCENT_DEFINE_VOXEL_AVERAGE_PAIR(mergeAlbedoNormal, voxelAlbedo, voxelNormal)

struct Triangle {
  vec4 s0, s1, s2;  // corners in voxel units, dominant axis last; w: s0 depth gradient x, s1 gradient y, s2 axis
  uvec4 columns;    // x first candidate column (x | y << 16), y columns across | down << 16, z the triangle, w 0
  vec4 uv01;        // texcoords of corners 0 and 1, of the set the base colour reads
  vec4 uv2;         // the same of corner 2, texture levels of the base colour and emissive textures
  vec4 n0, n1, n2;  // world normals; w: the corner's 1 - COLOR_0 (RGBA8 bits; lib/vertex_color.glsl)
};

float textureLevel(vec2 size, float uvArea, float worldArea) {
  float texelsPerMetre = sqrt(uvArea * size.x * size.y / max(worldArea, 1e-30));
  return log2(max(texelsPerMetre * voxelSize(), 1e-8));
}

// Sets up triangle t of the draw; returns its number of candidate columns (0: none, or degenerate).
uint setupTriangle(uint t, out Triangle tri) {
  tri = Triangle(vec4(0.0), vec4(0.0), vec4(0.0), uvec4(0u), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
  if (t >= triangles.y) return 0u;
  GpuDraw draw = draws[drawIndex];
  vec3 world[3], v[3], n[3];
  vec4 uv[3];  // xy TEXCOORD_0, zw TEXCOORD_1
  uint colors[3];
  for (int i = 0; i < 3; ++i) {
    uint vertex = indexData[triangles.x + 3u * t + uint(i)] + triangles.z;
    uint base = vertex * 12u;
    colors[i] = sceneHasColors() ? packUnorm4x8(1.0 - vertexColor(vertex)) : 0u;
    vec3 position = vec3(vertexData[base], vertexData[base + 1u], vertexData[base + 2u]);
    n[i] = mat3(draw.normalMatrix) * vec3(vertexData[base + 3u], vertexData[base + 4u], vertexData[base + 5u]);
    uv[i] = vec4(vertexData[base + 10u], vertexData[base + 11u], texcoord1(vertex));
    world[i] = (draw.model * vec4(position, 1.0)).xyz;
    v[i] = worldToVoxel(world[i]);
  }
  vec3 normal = cross(v[1] - v[0], v[2] - v[0]);
  int axis = dominantAxis(normal);
  vec3 s0 = voxelSwizzle(v[0], axis), s1 = voxelSwizzle(v[1], axis), s2 = voxelSwizzle(v[2], axis);
  vec3 sn = voxelSwizzle(normal, axis);
  if (abs(sn.z) < 1e-20) return 0u;  // zero-area triangle (the rasterizer path drops it too)
  float resolution = voxel.volume.x;
  vec3 lo = min(s0, min(s1, s2)), hi = max(s0, max(s1, s2));
  if (any(greaterThanEqual(lo, vec3(resolution))) || any(lessThan(hi, vec3(0.0)))) return 0u;  // outside
  ivec2 first = clamp(ivec2(floor(lo.xy - 1e-4)), ivec2(0), ivec2(resolution - 1.0));
  ivec2 last = clamp(ivec2(floor(hi.xy + 1e-4)), ivec2(0), ivec2(resolution - 1.0));
  float worldArea = 0.5 * length(cross(world[1] - world[0], world[2] - world[0]));
  GpuMaterial material = materials[draw.indices.x];  // each slot's texture transform scales its texel area
  // The area of the triangle in the texcoords that slot reads.
  vec2 e0 = materialUvSet(material, LUCENT_TEX_BASE_COLOR, uv[1] - uv[0]);
  vec2 e1 = materialUvSet(material, LUCENT_TEX_BASE_COLOR, uv[2] - uv[0]);
  float baseUvArea = 0.5 * abs(e0.x * e1.y - e0.y * e1.x);
  e0 = materialUvSet(material, LUCENT_TEX_EMISSIVE, uv[1] - uv[0]);
  e1 = materialUvSet(material, LUCENT_TEX_EMISSIVE, uv[2] - uv[0]);
  float emissiveUvArea = 0.5 * abs(e0.x * e1.y - e0.y * e1.x);
  tri.s0 = vec4(s0, -sn.x / sn.z);  // depth on the plane: s0.z + gx (x - s0.x) + gy (y - s0.y)
  tri.s1 = vec4(s1, -sn.y / sn.z);
  tri.s2 = vec4(s2, float(axis));
  uvec2 count = uvec2(last - first + 1);
  tri.columns = uvec4(uint(first.x) | (uint(first.y) << 16), count.x | (count.y << 16), t, 0u);
  const uint baseSlot = LUCENT_TEX_BASE_COLOR;
  tri.uv01 = vec4(materialUvSet(material, baseSlot, uv[0]), materialUvSet(material, baseSlot, uv[1]));
  tri.uv2 = vec4(materialUvSet(material, baseSlot, uv[2]),
                 textureLevel(vec2(textureSize(baseColorTexture, 0)),
                              baseUvArea * materialUvScale(material, LUCENT_TEX_BASE_COLOR), worldArea),
                 textureLevel(vec2(textureSize(emissiveTexture, 0)),
                              emissiveUvArea * materialUvScale(material, LUCENT_TEX_EMISSIVE), worldArea));

  tri.n0 = vec4(n[0], uintBitsToFloat(colors[0]));
  tri.n1 = vec4(n[1], uintBitsToFloat(colors[1]));
  tri.n2 = vec4(n[2], uintBitsToFloat(colors[2]));
  return count.x * count.y;
}

// Barycentric weights of the point of the triangle nearest p (p projected on its plane, clamped into it).
vec3 nearestBarycentrics(vec3 p, vec3 a, vec3 b, vec3 c) {
  vec3 e0 = b - a, e1 = c - a, d = p - a;
  float d00 = dot(e0, e0), d01 = dot(e0, e1), d11 = dot(e1, e1), d20 = dot(d, e0), d21 = dot(d, e1);
  float denominator = d00 * d11 - d01 * d01;
  if (!(abs(denominator) > 1e-30)) return vec3(1.0 / 3.0);
  float wb = (d11 * d20 - d01 * d21) / denominator, wc = (d00 * d21 - d01 * d20) / denominator;
  vec3 w = max(vec3(1.0 - wb - wc, wb, wc), vec3(0.0));
  return w / max(w.x + w.y + w.z, 1e-30);
}

// Writes one voxel's attributes (each in [0, 1]) with one compare-and-swap average per attribute.
void writeVoxelDirect(ivec3 v, vec3 albedo, vec3 normal, vec3 emission) {
  mergeAlbedoNormal(v, clamp(albedo, 0.0, 1.0) * 255.0, clamp(normal, 0.0, 1.0) * 255.0, 1u);
  if (voxel.modes.z != 0u) averageEmission(v, emission);
}

#if !defined(LUCENT_VOXELIZE_LARGE) && LUCENT_VOXEL_GROUP_SLOTS > 0
// Group averages (voxel.groupAverageSlots): 64 neighbouring triangles of a draw write many of the same voxels, and
// the compare-and-swap loops of writers to one voxel retry once for every writer that lands before them. So the
// group first sums its writes per voxel in a shared hash table (open addressing, a few probes), then merges each
// voxel's sum into the volume with one weighted compare-and-swap loop per attribute (MERGE in
// lib/voxel_atomics.glsl). A write that finds no free slot takes the direct path; the result is the same average.
// Sums are fixed point in 1/16 of an 8-bit step: at most 64 x 256 columns x 3 layers writes of 4080 fit 32 bits.
#if (LUCENT_VOXEL_GROUP_SLOTS & (LUCENT_VOXEL_GROUP_SLOTS - 1)) != 0
#error "LUCENT_VOXEL_GROUP_SLOTS must be a power of two"
#endif
const uint EMPTY_SLOT = 0xffffffffu, SLOT_PROBES = 8u;
shared uint slotVoxel[LUCENT_VOXEL_GROUP_SLOTS];   // x + r (y + r z), or EMPTY_SLOT
shared uint slotCount[LUCENT_VOXEL_GROUP_SLOTS];   // writes summed
shared uint slotSum[LUCENT_VOXEL_GROUP_SLOTS * 9];  // albedo, normal, emission (rgb each), 16ths of 8-bit steps

void clearSlots(uint t) {
  for (uint s = t; s < uint(LUCENT_VOXEL_GROUP_SLOTS); s += uint(LUCENT_VOXELIZE_GROUP)) {
    slotVoxel[s] = EMPTY_SLOT;
    slotCount[s] = 0u;
    for (uint c = 0u; c < 9u; ++c) slotSum[9u * s + c] = 0u;
  }
}

void addToSlot(uint s, uint offset, vec3 value) {
  uvec3 q = uvec3(clamp(value, 0.0, 1.0) * (255.0 * 16.0) + 0.5);
  atomicAdd(slotSum[9u * s + offset], q.x);
  atomicAdd(slotSum[9u * s + offset + 1u], q.y);
  atomicAdd(slotSum[9u * s + offset + 2u], q.z);
}

void writeVoxel(ivec3 v, vec3 albedo, vec3 normal, vec3 emission) {
  uint r = uint(voxelResolution()), key = uint(v.x) + r * (uint(v.y) + r * uint(v.z));
  uint home = (key * 2654435761u) >> (32u - uint(findMSB(uint(LUCENT_VOXEL_GROUP_SLOTS))));  // Fibonacci hashing
  for (uint probe = 0u; probe < SLOT_PROBES; ++probe) {
    uint s = (home + probe) & uint(LUCENT_VOXEL_GROUP_SLOTS - 1);
    uint previous = atomicCompSwap(slotVoxel[s], EMPTY_SLOT, key);
    if (previous != EMPTY_SLOT && previous != key) continue;
    atomicAdd(slotCount[s], 1u);
    addToSlot(s, 0u, albedo);
    addToSlot(s, 3u, normal);
    if (voxel.modes.z != 0u) addToSlot(s, 6u, emission);
    return;
  }
  writeVoxelDirect(v, albedo, normal, emission);
}

// After a barrier: every filled slot's sums merged into the volumes.
void flushSlots(uint t) {
  uint r = uint(voxelResolution());
  for (uint s = t; s < uint(LUCENT_VOXEL_GROUP_SLOTS); s += uint(LUCENT_VOXELIZE_GROUP)) {
    uint key = slotVoxel[s], n = slotCount[s];
    if (key == EMPTY_SLOT || n == 0u) continue;
    ivec3 v = ivec3(key % r, (key / r) % r, key / (r * r));
    float scale = 1.0 / (16.0 * float(n));
    mergeAlbedoNormal(v, vec3(slotSum[9u * s], slotSum[9u * s + 1u], slotSum[9u * s + 2u]) * scale,
                      vec3(slotSum[9u * s + 3u], slotSum[9u * s + 4u], slotSum[9u * s + 5u]) * scale, n);
    if (voxel.modes.z != 0u)
      mergeEmission(v, vec3(slotSum[9u * s + 6u], slotSum[9u * s + 7u], slotSum[9u * s + 8u]) * scale, n);
  }
}
#else
void writeVoxel(ivec3 v, vec3 albedo, vec3 normal, vec3 emission) { writeVoxelDirect(v, albedo, normal, emission); }
#endif

// Writes the triangle into the voxels of candidate column `local` that it overlaps.
void voxelizeColumn(Triangle tri, uint local) {
  uint across = tri.columns.y & 0xffffu;
  int x = int((tri.columns.x & 0xffffu) + local % across), y = int((tri.columns.x >> 16) + local / across);
  vec3 s0 = tri.s0.xyz, s1 = tri.s1.xyz, s2 = tri.s2.xyz;
  float gx = tri.s0.w, gy = tri.s1.w;
  int axis = int(tri.s2.w);
  // The layers the plane crosses inside the column, within the triangle's own depth extent.
  float centre = s0.z + gx * (float(x) + 0.5 - s0.x) + gy * (float(y) + 0.5 - s0.y);
  float halfChange = 0.5 * (abs(gx) + abs(gy));
  float lo = max(min(s0.z, min(s1.z, s2.z)), centre - halfChange);
  float hi = min(max(s0.z, max(s1.z, s2.z)), centre + halfChange);
  int resolution = voxelResolution();
  if (hi < 0.0 || lo >= float(resolution)) return;
  int firstLayer = clamp(int(floor(lo - 1e-4)), 0, resolution - 1), lastLayer = clamp(int(floor(hi + 1e-4)), 0, resolution - 1);
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  bool emissiveSecond = (material.flags.w & (256u << LUCENT_TEX_EMISSIVE)) != 0u;
  bool otherSet = voxel.modes.z != 0u && emissiveSecond != ((material.flags.w & (256u << LUCENT_TEX_BASE_COLOR)) != 0u);
  for (int layer = firstLayer; layer <= lastLayer; ++layer) {
    ivec3 swizzled = ivec3(x, y, layer);
    if (!triangleOverlapsVoxel(swizzled, s0, s1, s2)) continue;
    ivec3 v = voxelUnswizzle(swizzled, axis);
    if (any(lessThan(v, regionMin)) || any(greaterThanEqual(v, regionMax))) continue;
    vec3 w = nearestBarycentrics(vec3(swizzled) + 0.5, s0, s1, s2);
    vec2 baseUv = w.x * tri.uv01.xy + w.y * tri.uv01.zw + w.z * tri.uv2.xy;
    // The triangle holds the base colour's set; the emission may read the other (then its corners are read here).
    vec4 uv = vec4(baseUv, baseUv);
    if (otherSet) {
      vec2 other = vec2(0.0);
      for (int i = 0; i < 3; ++i) {
        uint vertex = indexData[triangles.x + 3u * tri.columns.z + uint(i)] + triangles.z;
        vec2 corner = emissiveSecond ? texcoord1(vertex) : vec2(vertexData[vertex * 12u + 10u], vertexData[vertex * 12u + 11u]);
        other += w[i] * corner;
      }
      uv = emissiveSecond ? vec4(baseUv, other) : vec4(other, baseUv);
    }
    vec4 color = 1.0 - (w.x * unpackUnorm4x8(floatBitsToUint(tri.n0.w)) + w.y * unpackUnorm4x8(floatBitsToUint(tri.n1.w)) +
                        w.z * unpackUnorm4x8(floatBitsToUint(tri.n2.w)));
    vec4 baseColor = color * material.baseColorFactor * textureLod(baseColorTexture, materialUv(material, LUCENT_TEX_BASE_COLOR, uv), tri.uv2.z);
    if (material.flags.x == LUCENT_ALPHA_MASK && baseColor.a < material.emissive.w) continue;
    vec3 N = normalize(w.x * tri.n0.xyz + w.y * tri.n1.xyz + w.z * tri.n2.xyz);
    vec3 emission = vec3(0.0);
    if (voxel.modes.z != 0u) emission = material.emissive.rgb * textureLod(emissiveTexture, materialUv(material, LUCENT_TEX_EMISSIVE, uv), tri.uv2.w).rgb;
    writeVoxel(v, baseColor.rgb, N * 0.5 + 0.5, emission / voxel.emission.x);
  }
}

#ifdef LUCENT_VOXELIZE_LARGE
void main() {
  uint index = gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y;
  if (index >= largeData[4u * largeRegion.x + 3u]) return;  // the same for the whole group
  Triangle tri;
  uint count = setupTriangle(largeData[largeRegion.y + index], tri);  // every thread sets it up: no barrier, few such triangles
  for (uint i = gl_LocalInvocationIndex; i < count; i += uint(LUCENT_VOXELIZE_LARGE_GROUP)) voxelizeColumn(tri, i);
}
#else
shared Triangle groupTriangles[LUCENT_VOXELIZE_GROUP];
#include "lib/group_runs.glsl"

void main() {
  uint t = gl_LocalInvocationIndex;
#if LUCENT_VOXEL_GROUP_SLOTS > 0
  clearSlots(t);  // the scan's first barrier orders it before any write
#endif
  uint triangle = (gl_WorkGroupID.x + gl_NumWorkGroups.x * gl_WorkGroupID.y) * uint(LUCENT_VOXELIZE_GROUP) + t;
  Triangle tri;
  uint count = setupTriangle(triangle, tri);
  if (count > LARGE_TRIANGLE_COLUMNS) {
    // The large-triangle pass's groups: x up to 65535, y rows of them (the pass skips indices past the count).
    uint header = 4u * largeRegion.x;
    uint index = atomicAdd(largeData[header + 3u], 1u);
    largeData[largeRegion.y + index] = triangle;
    atomicMax(largeData[header], min(index + 1u, 65535u));
    atomicMax(largeData[header + 1u], index / 65535u + 1u);
    count = 0u;
  }
  groupTriangles[t] = tri;
  groupEnds[t] = count;
  LUCENT_GROUP_RUNS_SCAN(t)
  uint total = groupEnds[LUCENT_VOXELIZE_GROUP - 1];  // at most 64 x LARGE_TRIANGLE_COLUMNS
  for (uint i = t; i < total; i += uint(LUCENT_VOXELIZE_GROUP)) {
    uint j = groupRunHolding(i);
    voxelizeColumn(groupTriangles[j], i - groupRunStart(j));
  }
#if LUCENT_VOXEL_GROUP_SLOTS > 0
  barrier();
  flushSlots(t);
#endif
}
#endif
