#version 450 core
#ifdef LUCENT_RASTER_INT64
#extension GL_ARB_gpu_shader_int64 : require
#extension GL_NV_shader_atomic_int64 : require
#endif
// Visibility buffer rasterized in compute (render.rasterizer = compute): the same per-pixel answer as
// visibility.frag (the nearest surface's packed draw and triangle, lib/visibility.glsl, and its reversed depth),
// without the raster front end and fragment stage, which are a small part of compute-first GPUs such as the H100.
// Each pixel is a word in a storage buffer (LUCENT_SSBO_RASTER_PIXELS), won with atomicMax; positive floats order
// like their bits, and with reversed depth the nearer surface is the larger.
// - LUCENT_RASTER_INT64 (GL_NV_shader_atomic_int64, render.rasterInt64): one pass, one 64-bit atomicMax of
//   depth bits << 32 | id per fragment;
// - else (llvmpipe has no 64-bit atomics) two passes over the triangles by this one program, chosen by a uniform
//   (rasterPass.x): pass 0 atomicMax of the depth bits into words [0, n); pass 1, where a fragment's depth equals
//   the stored one, atomicMax of its id into words [n, 2n). Ties between coplanar triangles go to the larger id in
//   both, the same every frame. Both passes must compute bit for bit the same depth for the same fragment: the same
//   program does both, and every value on the way is `precise` (no fused multiply-adds, no reassociation).
// - LUCENT_RASTER_RESOLVE: a thread per pixel copies the words into the R32F depth and R32UI visibility textures the
//   later passes sample.
//
// Per batch of draws (the opaque ones, or one alpha-masked draw), four dispatches:
// - triangle setup (default): an invocation per triangle of one draw transforms its corners (the expression of
//   depth_prepass.vert), rejects it outside the frustum, culls back faces of single-sided materials (the hardware
//   path's glCullFace), and rasterizes a triangle whose pixel-centre bounding box holds at most LUCENT_RASTER_SMALL
//   pixels itself; a larger one is listed (its window corners, RasterTriangle). A triangle with a corner beyond the
//   near plane or a guard band is listed for clipping instead;
// - LUCENT_RASTER_CLIP: those clipped (Sutherland-Hodgman, at most 6 triangles) and rasterized or listed the same way;
// - LUCENT_RASTER_EXPAND: a work group per listed triangle lists the 32x32-pixel tiles (LUCENT_RASTER_TILE) its box
//   and edges may touch, testing them in parallel;
// - LUCENT_RASTER_TILES: a fixed number of work groups walk the tile list, a 16x16 group per tile, each invocation
//   testing up to 2x2 pixels of the tile inside the triangle's box.
// Coverage: pixel centres, edge functions evaluated from each pixel, exactly antisymmetric in the edge's two corners
// (the same roundings in the same order, negated), so neighbouring triangles agree on their shared edge, with a
// top-left rule for centres exactly on an edge: watertight, no pixel drawn twice by a mesh's two triangles. Corners
// are not snapped to a subpixel grid: the antisymmetry does not need it, and llvmpipe, which snaps for coverage,
// interpolates depth from the unsnapped corners (snapping here moved depths by up to 1.5e-4 against it). A pixel
// centre within rounding of an edge may go to the other triangle than a fixed-point rasterizer gives it.
// A triangle that does not fit the lists is rasterized by its own invocation, a listed triangle whose tiles do not
// fit by its work group (both counted in RasterCounters.counts.z): slower, never dropped. Loops are bounded by the viewport and the lists (llvmpipe allows 65,535
// iterations per loop).
// LUCENT_ALPHA_MASKED: alpha-masked draws (one batch each, their base colour texture bound) test the texture's
// alpha against the cutoff per fragment, with the texcoord's screen derivatives of the pixel's neighbours right and
// up (what gbuffer_resolve.comp uses for the G-buffer).
#include "lib/common.glsl"
#include "lib/visibility.glsl"
#include "lib/texcoord1.glsl"
#include "lib/vertex_color.glsl"

#if defined(LUCENT_RASTER_TILES) || defined(LUCENT_RASTER_RESOLVE) || defined(LUCENT_RASTER_EXPAND)
layout(local_size_x = 16, local_size_y = 16) in;
#else
layout(local_size_x = LUCENT_RASTER_GROUP) in;
#endif

layout(binding = LUCENT_TEX_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(binding = LUCENT_IMG_RASTER_DEPTH, r32f) uniform writeonly image2D depthImage;
layout(binding = LUCENT_IMG_RASTER_VISIBILITY, r32ui) uniform writeonly uimage2D visibilityImage;
#ifdef LUCENT_RASTER_INT64
layout(std430, binding = LUCENT_SSBO_RASTER_PIXELS) coherent buffer PixelBlock { uint64_t nearest[]; };
#else
layout(std430, binding = LUCENT_SSBO_RASTER_PIXELS) coherent buffer PixelBlock { uint nearest[]; };
#endif
layout(location = LUCENT_LOC_DRAW_INDEX) uniform uint drawIndex;
layout(location = LUCENT_LOC_RASTER_TRIANGLES) uniform uvec4 triangles;  // first index, count, base vertex,
                                                                        // w bit 0: cull back faces
layout(location = LUCENT_LOC_RASTER_PASS) uniform uvec4 rasterPass;  // x pass (0 depth, 1 ids), y the batch's
                                                                     // counters, capacities: z listed triangles,
                                                                     // w tiles

layout(std430, binding = LUCENT_SSBO_SCENE_VERTICES) readonly buffer VertexBlock { float vertexData[]; };
layout(std430, binding = LUCENT_SSBO_SCENE_INDICES) readonly buffer IndexBlock { uint indexData[]; };
layout(std430, binding = LUCENT_SSBO_RASTER_COUNTERS) buffer CounterBlock { RasterCounters counters[]; };
layout(std430, binding = LUCENT_SSBO_RASTER_TRIANGLES) buffer TriangleBlock { RasterTriangle listed[]; };
layout(std430, binding = LUCENT_SSBO_RASTER_TILES) buffer TileBlock { uvec2 tiles[]; };  // triangle, tile x | y << 16
layout(std430, binding = LUCENT_SSBO_RASTER_CLIPPED) buffer ClipBlock { uvec4 clipped[]; };
layout(location = LUCENT_LOC_RASTER_CLIP_CAPACITY) uniform uint clipCapacity;

const uint NONE = 0xffffffffu;

// Twice the signed area of (a, b, p): positive when p lies left of a -> b (window space, y up). Swapping a and b
// negates it exactly: both products are the same products, and x - y rounds to exactly -(y - x).
float edge(vec2 a, vec2 b, vec2 p) {
  precise float t1 = (a.x - p.x) * (b.y - p.y);
  precise float t2 = (a.y - p.y) * (b.x - p.x);
  precise float e = t1 - t2;
  return e;
}

// Top-left rule (y up, counter-clockwise): a centre exactly on an edge belongs to the triangle whose edge runs
// downwards, or leftwards when horizontal; the neighbour sees the reversed edge and leaves the centre out.
bool covers(float e, vec2 a, vec2 b) {
  vec2 d = b - a;
  return e > 0.0 || (e == 0.0 && (d.y < 0.0 || (d.y == 0.0 && d.x < 0.0)));
}

struct Window {
  vec4 v[3];  // window x, y, reversed depth, 1/w
  vec3 uv[3];  // the texcoord set the base colour reads (xy) and 1 - COLOR_0's alpha (z; lib/vertex_color.glsl), both for the alpha test
  uint id;
};

// The pixel-centre box (inclusive) of a window triangle within the viewport; empty when min > max.
ivec4 pixelBox(Window w) {
  vec2 lo = min(min(w.v[0].xy, w.v[1].xy), w.v[2].xy), hi = max(max(w.v[0].xy, w.v[1].xy), w.v[2].xy);
  ivec2 size = ivec2(frame.viewport.xy);
  ivec2 first = max(ivec2(ceil(lo - 0.5)), ivec2(0));
  ivec2 last = min(ivec2(floor(hi - 0.5)), size - 1);
  return ivec4(first, last);
}

// The texcoord and 1 - vertex alpha at a window point (perspective-correct) from its edge values.
vec3 texcoordAt(Window w, vec2 p) {
  vec3 e = vec3(edge(w.v[1].xy, w.v[2].xy, p), edge(w.v[2].xy, w.v[0].xy, p), edge(w.v[0].xy, w.v[1].xy, p));
  vec3 q = e * vec3(w.v[0].w, w.v[1].w, w.v[2].w);
  q /= q.x + q.y + q.z;
  return w.uv[0] * q.x + w.uv[1] * q.y + w.uv[2] * q.z;
}

bool alphaPasses(Window w, vec2 p) {
#ifdef LUCENT_ALPHA_MASKED
  GpuMaterial material = materials[draws[drawIndex].indices.x];
  vec3 at = texcoordAt(w, p);
  vec2 uv = at.xy;
  vec2 dx = texcoordAt(w, p + vec2(1.0, 0.0)).xy - uv, dy = texcoordAt(w, p + vec2(0.0, 1.0)).xy - uv;
  const uint slot = LUCENT_TEX_BASE_COLOR;
  // The corners hold the set the slot reads already, so both sets are that one.
  float alpha = (1.0 - at.z) * material.baseColorFactor.a *
                textureGrad(baseColorTexture, materialUv(material, slot, uv.xyxy), materialUvDelta(material, slot, dx.xyxy),
                            materialUvDelta(material, slot, dy.xyxy)).a;
  return alpha >= material.emissive.w;
#else
  return true;
#endif
}

// One pixel centre: coverage, depth, then this pass's atomic.
void fragment(Window w, float area, ivec2 pixel) {
  vec2 p = vec2(pixel) + 0.5;
  float e0 = edge(w.v[1].xy, w.v[2].xy, p), e1 = edge(w.v[2].xy, w.v[0].xy, p), e2 = edge(w.v[0].xy, w.v[1].xy, p);
  if (!covers(e0, w.v[1].xy, w.v[2].xy) || !covers(e1, w.v[2].xy, w.v[0].xy) || !covers(e2, w.v[0].xy, w.v[1].xy))
    return;
  precise float depth = (e0 * w.v[0].z + e1 * w.v[1].z + e2 * w.v[2].z) / area;
  if (!(depth > 0.0)) return;  // beyond the far plane (reversed depth 0 is also the cleared "nothing drawn")
  uint bits = floatBitsToUint(min(depth, 1.0));
  uint i = uint(pixel.y) * uint(frame.viewport.x) + uint(pixel.x);
#ifdef LUCENT_RASTER_INT64
  uint64_t value = packUint2x32(uvec2(w.id, bits));  // x the low half
  if (value > nearest[i] && alphaPasses(w, p)) atomicMax(nearest[i], value);
#else
  uint stored = nearest[i];
  if (rasterPass.x == 0u) {
    if (bits > stored && alphaPasses(w, p)) atomicMax(nearest[i], bits);
  } else if (bits == stored && alphaPasses(w, p)) {
    uint pixels = uint(frame.viewport.x) * uint(frame.viewport.y);  // in integers: a float product rounds past 2^24
    atomicMax(nearest[pixels + i], w.id);
  }
#endif
}

// Whether any pixel centre of a tile may lie inside the triangle: no edge is negative over the whole tile (each
// edge tested at the tile corner furthest inside, the tile grown by a pixel against rounding).
bool tileTouches(Window w, ivec2 tile) {
  vec2 lo = vec2(tile * LUCENT_RASTER_TILE) - 0.5, hi = vec2((tile + 1) * LUCENT_RASTER_TILE) + 0.5;
  for (int k = 0; k < 3; ++k) {
    vec2 a = w.v[k].xy, b = w.v[(k + 1) % 3].xy;
    vec2 corner = vec2(a.y - b.y > 0.0 ? hi.x : lo.x, b.x - a.x > 0.0 ? hi.y : lo.y);
    if (edge(a, b, corner) < 0.0) return false;
  }
  return true;
}

Window loadListed(uint record) {
  RasterTriangle t = listed[record];
  Window w;
  w.v = vec4[3](t.v0, t.v1, t.v2);
  vec3 z = unpackUnorm4x8(t.extra.w).xyz;
  w.uv = vec3[3](vec3(t.uv01.xy, z.x), vec3(t.uv01.zw, z.y), vec3(uintBitsToFloat(t.extra.xy), z.z));
  w.id = t.extra.z;
  return w;
}

// The pixels of one tile inside the triangle's box, `threads` invocations sharing them out.
void rasterizeTile(Window w, ivec2 tile, uint thread, int threads) {
  float area = edge(w.v[0].xy, w.v[1].xy, w.v[2].xy);
  ivec4 box = pixelBox(w);
  ivec2 first = max(box.xy, tile * LUCENT_RASTER_TILE), last = min(box.zw, (tile + 1) * LUCENT_RASTER_TILE - 1);
  ivec2 size = last - first + 1;
  for (int k = int(thread); k < size.x * size.y; k += threads) fragment(w, area, first + ivec2(k % size.x, k / size.x));
}

#if defined(LUCENT_RASTER_RESOLVE)

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy), size = ivec2(frame.viewport.xy);
  if (pixel.x >= size.x || pixel.y >= size.y) return;
  uint i = uint(pixel.y) * uint(size.x) + uint(pixel.x);
#ifdef LUCENT_RASTER_INT64
  uvec2 word = unpackUint2x32(nearest[i]);  // x id, y depth bits
#else
  uvec2 word = uvec2(nearest[uint(size.x) * uint(size.y) + i], nearest[i]);
#endif
  imageStore(depthImage, pixel, vec4(uintBitsToFloat(word.y)));
  imageStore(visibilityImage, pixel, uvec4(word.x));
}

#elif defined(LUCENT_RASTER_EXPAND)

shared uint groupTouched, groupStart, groupCursor;

// A work group per listed triangle: its invocations test the tiles of its box in parallel, reserve room for all the
// tiles it may touch at once, and list them. When the list is full the whole group draws the triangle's box
// instead (and marks the room it reserved below the end as empty). Control flow between the barriers depends only
// on values the whole group shares.
void main() {
  uint slot = rasterPass.y, thread = gl_LocalInvocationIndex;
  uint count = min(counters[slot].counts.x, rasterPass.z);
  for (uint record = gl_WorkGroupID.x; record < count; record += gl_NumWorkGroups.x) {
    Window w = loadListed(record);
    ivec4 box = pixelBox(w), tileBox = box / LUCENT_RASTER_TILE;
    int across = tileBox.z - tileBox.x + 1, inBox = across * (tileBox.w - tileBox.y + 1);
    if (thread == 0u) {
      groupTouched = 0u;
      groupCursor = 0u;
    }
    barrier();
    uint mine = 0u;
    for (int k = int(thread); k < inBox; k += 256)
      mine += tileTouches(w, tileBox.xy + ivec2(k % across, k / across)) ? 1u : 0u;
    atomicAdd(groupTouched, mine);
    barrier();
    if (thread == 0u) groupStart = atomicAdd(counters[slot].counts.y, groupTouched);
    barrier();
    uint start = groupStart, end = start + groupTouched;
    if (end <= rasterPass.w && end >= start) {
      uint next = start + atomicAdd(groupCursor, mine);
      for (int k = int(thread); k < inBox; k += 256) {
        ivec2 tile = tileBox.xy + ivec2(k % across, k / across);
        if (tileTouches(w, tile)) tiles[next++] = uvec2(record, uint(tile.x) | (uint(tile.y) << 16u));
      }
    } else {
      if (thread == 0u) atomicAdd(counters[slot].counts.z, 1u);
      for (uint e = start + thread; e < min(end, rasterPass.w) && e >= start; e += 256u) tiles[e] = uvec2(NONE, 0u);
      float area = edge(w.v[0].xy, w.v[1].xy, w.v[2].xy);
      ivec2 size = box.zw - box.xy + 1;
      for (int k = int(thread); k < size.x * size.y; k += 256) fragment(w, area, box.xy + ivec2(k % size.x, k / size.x));
    }
    barrier();  // the shared counters are reset for the next triangle
  }
}

#elif defined(LUCENT_RASTER_TILES)

void main() {
  uint count = min(counters[rasterPass.y].counts.y, rasterPass.w);
  for (uint entry = gl_WorkGroupID.x; entry < count; entry += gl_NumWorkGroups.x) {
    uvec2 item = tiles[entry];
    if (item.x == NONE) continue;  // reserved by a triangle that did not fit: its group drew it
    rasterizeTile(loadListed(item.x), ivec2(item.y & 0xffffu, item.y >> 16u), gl_LocalInvocationIndex, 256);
  }
}

#else

// Rasterizes one window triangle: itself when small, else listed for the tile passes (or itself when the list is
// full).
void rasterize(Window w, bool cullBack) {
  float area = edge(w.v[0].xy, w.v[1].xy, w.v[2].xy);
  if (area == 0.0 || isnan(area)) return;
  if (area < 0.0) {
    if (cullBack) return;
    vec4 v = w.v[1];  // double-sided: the back face, counter-clockwise (each edge exactly reversed)
    w.v[1] = w.v[2];
    w.v[2] = v;
    vec3 uv = w.uv[1];
    w.uv[1] = w.uv[2];
    w.uv[2] = uv;
    area = edge(w.v[0].xy, w.v[1].xy, w.v[2].xy);
  }
  ivec4 box = pixelBox(w);
  if (box.x > box.z || box.y > box.w) return;  // no pixel centre inside the box
  uint pixels = uint(box.z - box.x + 1) * uint(box.w - box.y + 1);
  uint record = pixels <= uint(LUCENT_RASTER_SMALL) ? NONE : atomicAdd(counters[rasterPass.y].counts.x, 1u);
  if (record < rasterPass.z) {
    // 1 - the vertex alphas in 8 bits, as the scene stores them.
    listed[record] = RasterTriangle(w.v[0], w.v[1], w.v[2], vec4(w.uv[0].xy, w.uv[1].xy),
                                    uvec4(floatBitsToUint(w.uv[2].xy), w.id,
                                          packUnorm4x8(vec4(w.uv[0].z, w.uv[1].z, w.uv[2].z, 0.0))));
    return;
  }
  if (record != NONE) atomicAdd(counters[rasterPass.y].counts.z, 1u);
  ivec2 size = box.zw - box.xy + 1;
  for (int k = 0; k < size.x * size.y; ++k) fragment(w, area, box.xy + ivec2(k % size.x, k / size.x));
}

Window toWindow(vec4 c0, vec4 c1, vec4 c2, vec3 uv[3], uint id) {
  vec4 c[3] = vec4[3](c0, c1, c2);
  Window w;
  for (int k = 0; k < 3; ++k) {
    precise vec3 ndc = c[k].xyz / c[k].w;
    precise vec2 window = (ndc.xy * 0.5 + 0.5) * frame.viewport.xy;
    w.v[k] = vec4(window, ndc.z, 1.0 / c[k].w);
  }
  w.uv = uv;
  w.id = id;
  return w;
}

// Clip planes, inside where dot(plane, clip position) >= 0: the near plane (reversed depth: z <= w) and a guard
// band of LUCENT_RASTER_GUARD pixels around the viewport, which keeps window coordinates, and so the edge functions'
// rounding, small.
vec4 clipPlane(int i) {
  vec2 guard = 1.0 + 2.0 * float(LUCENT_RASTER_GUARD) * frame.viewport.zw;  // in NDC units
  if (i == 0) return vec4(0.0, 0.0, -1.0, 1.0);
  if (i == 1) return vec4(-1.0, 0.0, 0.0, guard.x);
  if (i == 2) return vec4(1.0, 0.0, 0.0, guard.x);
  if (i == 3) return vec4(0.0, -1.0, 0.0, guard.y);
  return vec4(0.0, 1.0, 0.0, guard.y);
}

// A triangle's corners in clip space (depth_prepass.vert's expression), texcoords and 1 - vertex alphas; false for a
// corner that is not finite (such a triangle draws nothing, as on the rasterizer).
bool fetchTriangle(uint drawIndex, uint firstIndex, uint baseVertex, out vec4 c[3], out vec3 uv[3]) {
  mat4 model = draws[drawIndex].model;
  bool finite = true;
  for (int k = 0; k < 3; ++k) {
    uint vertex = indexData[firstIndex + uint(k)] + baseVertex;
    uint base = vertex * 12u;
    vec3 position = vec3(vertexData[base], vertexData[base + 1u], vertexData[base + 2u]);
    c[k] = frame.viewProjection * (model * vec4(position, 1.0));
#ifdef LUCENT_ALPHA_MASKED
    // The texcoord set the base colour reads (the alpha test's only texture).
    vec2 set = materialUvSet(materials[draws[drawIndex].indices.x], LUCENT_TEX_BASE_COLOR,
                             vec4(vertexData[base + 10u], vertexData[base + 11u], texcoord1(vertex)));
    uv[k] = vec3(set, sceneHasColors() ? 1.0 - vertexColor(vertex).a : 0.0);
#else
    uv[k] = vec3(0.0);  // only the alpha test reads texcoords
#endif
    finite = finite && !any(isnan(c[k])) && !any(isinf(c[k]));
  }
  return finite;
}

uint outsidePlanes(vec4 c[3]) {
  uint outside = 0u;
  for (int i = 0; i < 5; ++i)
    for (int k = 0; k < 3; ++k) outside |= dot(clipPlane(i), c[k]) < 0.0 ? 1u << i : 0u;
  return outside;
}

#ifdef LUCENT_RASTER_CLIP

// The listed triangles that cross the near plane or the guard band, clipped (Sutherland-Hodgman against the planes
// some corner lies beyond: at most 3 + 5 corners) and drawn as a fan. Kept out of the setup pass: its arrays and
// loops cost the setup's every invocation registers and time (a third of the pass on an H200).
void main() {
  uint count = min(counters[rasterPass.y].counts.w, clipCapacity);
  for (uint e = gl_GlobalInvocationID.x; e < count; e += gl_NumWorkGroups.x * LUCENT_RASTER_GROUP) {
    uvec4 item = clipped[e];  // x draw (bit 31: cull back faces), y first index, z base vertex, w id
    vec4 c[3];
    vec3 uv[3];
    fetchTriangle(item.x & 0x7fffffffu, item.y, item.z, c, uv);
    uint outside = outsidePlanes(c);
    vec4 poly[8], next[8];
    vec3 polyUv[8], nextUv[8];
    for (int k = 0; k < 3; ++k) {
      poly[k] = c[k];
      polyUv[k] = uv[k];
    }
    int n = 3;
    for (int i = 0; i < 5 && n >= 3; ++i) {
      if ((outside & (1u << i)) == 0u) continue;
      vec4 plane = clipPlane(i);
      int m = 0;
      for (int k = 0; k < n; ++k) {
        int j = (k + 1) % n;
        float dk = dot(plane, poly[k]), dj = dot(plane, poly[j]);
        if (dk >= 0.0 && m < 8) {
          next[m] = poly[k];
          nextUv[m++] = polyUv[k];
        }
        if ((dk >= 0.0) != (dj >= 0.0) && m < 8) {
          float s = dk / (dk - dj);
          next[m] = mix(poly[k], poly[j], s);
          nextUv[m++] = mix(polyUv[k], polyUv[j], s);
        }
      }
      n = m;
      for (int k = 0; k < n; ++k) {
        poly[k] = next[k];
        polyUv[k] = nextUv[k];
      }
    }
    for (int k = 1; k + 1 < n; ++k)
      rasterize(toWindow(poly[0], poly[k], poly[k + 1], vec3[3](polyUv[0], polyUv[k], polyUv[k + 1]), item.w),
                (item.x >> 31u) != 0u);
  }
}

#else

void main() {
  uint t = gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * LUCENT_RASTER_GROUP) + gl_GlobalInvocationID.x;
  if (t >= triangles.y) return;
  vec4 c[3];
  vec3 uv[3];
  if (!fetchTriangle(drawIndex, triangles.x + 3u * t, triangles.z, c, uv)) return;
  // Outside the frustum: all three corners beyond one of its planes (the far plane only where finite, z < 0).
  for (int axis = 0; axis < 2; ++axis) {
    if (c[0][axis] > c[0].w && c[1][axis] > c[1].w && c[2][axis] > c[2].w) return;
    if (c[0][axis] < -c[0].w && c[1][axis] < -c[1].w && c[2][axis] < -c[2].w) return;
  }
  if (c[0].z > c[0].w && c[1].z > c[1].w && c[2].z > c[2].w) return;
  if (c[0].z < 0.0 && c[1].z < 0.0 && c[2].z < 0.0) return;
  uint id = encodeVisibility(drawIndex, t).x;  // packed: the compute path runs only when the ids fit 32 bits
  bool cullBack = (triangles.w & 1u) != 0u;
  if (outsidePlanes(c) == 0u) {
    rasterize(toWindow(c[0], c[1], c[2], uv, id), cullBack);
    return;
  }
  // The clip list has room for every triangle of the scene: it cannot overflow.
  uint e = atomicAdd(counters[rasterPass.y].counts.w, 1u);
  if (e < clipCapacity)
    clipped[e] = uvec4(drawIndex | (cullBack ? 0x80000000u : 0u), triangles.x + 3u * t, triangles.z, id);
}

#endif
#endif
