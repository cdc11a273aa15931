#version 450 core
// Visibility G-buffer: lists, for every material, the 8x8-pixel tiles that show it (a counting sort of (tile,
// material) pairs), so the resolve can run one dispatch per material with that material's textures bound (GLSL 4.5
// indexes sampler arrays only with dynamically uniform values, and llvmpipe has no bindless textures) over whole
// tiles: neighbouring invocations shade neighbouring pixels, as a raster pass's quads do (texture fetches stay
// coherent, and llvmpipe, which filters a SIMD vector's lanes together, samples a scattered pixel list wrongly).
// Three variants:
// - LUCENT_BINS_COUNT: every tile (a work group) adds one to the bin of each material it holds;
// - LUCENT_BINS_OFFSETS: one group turns the counts into offsets (an exclusive prefix sum) and indirect dispatches;
// - LUCENT_BINS_SCATTER: the tiles again, each writing itself into the list of each material it holds.
// A tile visits its distinct materials one by one (the smallest pending first, found by a shared atomicMin): one
// round per material in the tile, at most 64 + 1, so every loop is bounded.
#include "lib/common.glsl"
#include "lib/visibility.glsl"

layout(std430, binding = LUCENT_SSBO_MATERIAL_BINS) buffer BinBlock { MaterialBin bins[]; };
layout(std430, binding = LUCENT_SSBO_MATERIAL_TILES) writeonly buffer TileBlock { uint tileList[]; };  // tile x | y << 16
layout(location = LUCENT_LOC_MATERIAL_COUNT) uniform uint materialCount;

#ifdef LUCENT_BINS_OFFSETS
layout(local_size_x = 256) in;
shared uint partial[256];

void main() {
  uint t = gl_LocalInvocationID.x;
  uint chunk = (materialCount + 255u) / 256u;  // each invocation sums a contiguous run of materials
  uint first = min(t * chunk, materialCount), last = min(first + chunk, materialCount);
  uint sum = 0u;
  for (uint m = first; m < last; ++m) sum += bins[m].counts.x;
  partial[t] = sum;
  barrier();
  for (uint stride = 1u; stride < 256u; stride <<= 1u) {  // inclusive Hillis-Steele scan
    uint add = t >= stride ? partial[t - stride] : 0u;
    barrier();
    partial[t] += add;
    barrier();
  }
  uint offset = partial[t] - sum;
  for (uint m = first; m < last; ++m) {
    uint count = bins[m].counts.x;
    bins[m].counts = uvec4(count, offset, 0u, 0u);
    // Rows of LUCENT_RESOLVE_ROW groups: a dispatch's x count may not pass 65,535 (a 4K frame has 129,600 tiles).
    bins[m].dispatch = uvec4(min(count, LUCENT_RESOLVE_ROW), (count + LUCENT_RESOLVE_ROW - 1u) / LUCENT_RESOLVE_ROW, 1u, 0u);
    offset += count;
  }
}
#else
layout(local_size_x = LUCENT_BIN_GROUP, local_size_y = LUCENT_BIN_GROUP) in;
layout(binding = LUCENT_TEX_VISIBILITY) uniform usampler2D visibility;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;

const uint NONE = 0xffffffffu;
shared uint leader;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  bool pending = pixel.x < size.x && pixel.y < size.y && texelFetch(gbufferDepth, pixel, 0).r > 0.0;
  uint material = pending ? draws[decodeVisibility(texelFetch(visibility, pixel, 0).xy).x - 1u].indices.x : NONE;
  uint t = gl_LocalInvocationIndex;
  for (uint round = 0u; round <= LUCENT_BIN_GROUP * LUCENT_BIN_GROUP; ++round) {
    if (t == 0u) leader = NONE;
    barrier();
    if (pending) atomicMin(leader, material);
    barrier();
    uint current = leader;  // the same for the whole group
    if (current == NONE) break;
#if defined(LUCENT_BINS_COUNT)
    if (t == 0u) atomicAdd(bins[current].counts.x, 1u);
#elif defined(LUCENT_BINS_SCATTER)
    if (t == 0u)
      tileList[bins[current].counts.y + atomicAdd(bins[current].counts.z, 1u)] =
          gl_WorkGroupID.x | (gl_WorkGroupID.y << 16u);
#else
#error "material_bins.comp needs one of LUCENT_BINS_COUNT, LUCENT_BINS_OFFSETS, LUCENT_BINS_SCATTER"
#endif
    if (pending && material == current) pending = false;
    barrier();
  }
}
#endif
