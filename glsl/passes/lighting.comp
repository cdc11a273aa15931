#version 450 core
// Deferred lighting in a compute shader: one thread per pixel reconstructs the surface from the G-buffer and sums
// punctual lights through the glTF BRDF, with PCF shadows for lights that own shadow-map layers, plus emission and
// cone-traced indirect light. Writes linear HDR radiance. Debug views replace the result with one channel.
// Built three ways:
// - brute force: every light for every pixel;
// - LUCENT_TILED, tiled deferred shading (Andersson 2009; Olsson & Assarsson 2011): a work group per
//   LUCENT_TILE_SIZE^2 tile finds the tile's depth range with shared atomics or a reduction, tests every light's
//   bounding sphere against the tile's frustum, keeps the survivors in a shared list, and each thread shades its
//   pixel from that list. Lights are culled in rounds of LUCENT_TILE_CAPACITY: a round's survivors always fit the
//   shared list, so no light is ever dropped, and a crowded tile only costs more rounds (counted in
//   LightCullStats), never a pass over every light for every pixel;
// - LUCENT_LIGHT_GRID, clustered deferred shading: each pixel sums the list of its cluster, built beforehand by the
//   light grid passes (engine/lighting).
#include "lib/common.glsl"
#include "lib/background.glsl"
#include "lib/packing.glsl"
#include "lib/brdf.glsl"
#include "lib/lights.glsl"
#include "lib/shadows.glsl"
#include "lib/shading.glsl"
#include "lib/light_culling.glsl"
#ifdef LUCENT_LIGHT_GRID
#include "lib/light_grid.glsl"
#endif

#ifdef LUCENT_TILED
layout(local_size_x = LUCENT_TILE_SIZE, local_size_y = LUCENT_TILE_SIZE) in;
layout(std430, binding = LUCENT_SSBO_LIGHT_CULL_STATS) buffer LightCullStatsBlock { LightCullStats cullStats; };
layout(std430, binding = LUCENT_SSBO_TILE_LISTS) writeonly buffer TileListBlock { uint tileLists[]; };
layout(location = LUCENT_LOC_EXPORT_TILE_LISTS) uniform uint exportStride;  // 0: off; else entries per tile
shared uint tileMinDepthBits, tileMaxDepthBits, tileLightCount;
shared uint tileLights[LUCENT_TILE_CAPACITY];
shared vec4 tilePlanes[4];   // view-space side planes (xyz normal pointing in, w offset)
shared vec2 tileDepthRange;  // view-space distance along -z of the nearest and farthest surface
shared vec3 tileBoxMin, tileBoxMax;  // view-space bounds of the tile's frustum between those depths
shared float reduceMin[LUCENT_TILE_SIZE * LUCENT_TILE_SIZE], reduceMax[LUCENT_TILE_SIZE * LUCENT_TILE_SIZE];
layout(location = LUCENT_LOC_TILE_OPTIONS) uniform uint tileOptions;  // bits: 0 box test, 1 reduction, 2 depth mask
shared uint tileDepthMask;  // 2.5D culling (Harada 2012): which of 32 depth cells between near and far hold surfaces
#else
layout(local_size_x = LUCENT_LIGHTING_GROUP, local_size_y = LUCENT_LIGHTING_GROUP) in;
#endif

layout(binding = LUCENT_TEX_GBUFFER_ALBEDO) uniform sampler2D gbufferAlbedo;
layout(binding = LUCENT_TEX_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(binding = LUCENT_TEX_GBUFFER_EMISSIVE) uniform sampler2D gbufferEmissive;
layout(binding = LUCENT_TEX_GBUFFER_DEPTH) uniform sampler2D gbufferDepth;
layout(binding = LUCENT_TEX_INDIRECT_DIFFUSE) uniform sampler2D indirectDiffuseTexture;
layout(binding = LUCENT_TEX_INDIRECT_SPECULAR) uniform sampler2D indirectSpecularTexture;
layout(binding = LUCENT_IMG_HDR, rgba16f) uniform writeonly image2D hdrImage;

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = ivec2(frame.viewport.xy);
  bool inside = pixel.x < size.x && pixel.y < size.y;  // tiles at the right and top edges are partly outside
  float depth = inside ? texelFetch(gbufferDepth, pixel, 0).r : 0.0;
  bool surface = depth > 0.0;  // reversed depth cleared to 0: nothing was drawn here
  uint view = frame.counts.y;

  vec4 albedoOcclusion = vec4(0.0), normalRoughMetal = vec4(0.0);
  vec3 emissive = vec3(0.0), N = vec3(0.0, 0.0, 1.0), position = vec3(0.0), V = vec3(0.0, 0.0, 1.0);
  if (surface) {
    albedoOcclusion = texelFetch(gbufferAlbedo, pixel, 0);
    normalRoughMetal = texelFetch(gbufferNormal, pixel, 0);
    emissive = texelFetch(gbufferEmissive, pixel, 0).rgb;
    N = decodeOctahedral(normalRoughMetal.xy);
    vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
    vec4 world = frame.inverseViewProjection * vec4(ndc, depth, 1.0);
    position = world.xyz / world.w;
    V = frame.cameraPosition.w > 0.0 ? -frame.cameraPosition.xyz  // orthographic: w flags a view direction
                                     : normalize(frame.cameraPosition.xyz - position);
  }
  float roughness = normalRoughMetal.z, metallic = normalRoughMetal.w;
  vec3 radiance = emissive;
  float shadowSum = 0.0;

#ifdef LUCENT_TILED
  const uint threads = uint(LUCENT_TILE_SIZE * LUCENT_TILE_SIZE);
  const uint capacity = uint(LUCENT_TILE_CAPACITY);
  // 1. The tile's depth range over its surface pixels (sky pixels take no part).
  //    Either shared-memory atomics on the depth bits, or a tree reduction in shared memory (lights.depthReduction).
  if ((tileOptions & 2u) == 0u) {
    if (gl_LocalInvocationIndex == 0u) {
      tileMinDepthBits = 0xffffffffu;
      tileMaxDepthBits = 0u;
    }
    barrier();
    if (surface) {
      atomicMin(tileMinDepthBits, floatBitsToUint(depth));  // positive floats order like their bits
      atomicMax(tileMaxDepthBits, floatBitsToUint(depth));
    }
    barrier();
  } else {
    uint t = gl_LocalInvocationIndex;
    reduceMin[t] = surface ? depth : 2.0;  // sentinels outside (0, 1]
    reduceMax[t] = surface ? depth : 0.0;
    barrier();
    for (uint stride = threads / 2u; stride > 0u; stride /= 2u) {
      if (t < stride) {
        reduceMin[t] = min(reduceMin[t], reduceMin[t + stride]);
        reduceMax[t] = max(reduceMax[t], reduceMax[t + stride]);
      }
      barrier();
    }
    if (t == 0u) {
      tileMinDepthBits = reduceMax[0] > 0.0 ? floatBitsToUint(reduceMin[0]) : 0xffffffffu;
      tileMaxDepthBits = floatBitsToUint(reduceMax[0]);
    }
    barrier();
  }
  bool tileHasSurface = tileMaxDepthBits != 0u;  // the same for the whole group
  // 2. The tile's frustum in view space: four side planes through its corners, its depth range, and the box
  //    around the slab (a sphere can touch all four planes' half-spaces near a frustum corner without touching the
  //    frustum; the box rejects most of those).
  if (gl_LocalInvocationIndex == 0u && tileHasSurface) {
    mat4 inverseProjection = inverse(frame.projection);
    float nearDepth = uintBitsToFloat(tileMaxDepthBits), farDepth = uintBitsToFloat(tileMinDepthBits);
    vec2 lo = vec2(gl_WorkGroupID.xy * uvec2(LUCENT_TILE_SIZE)) * frame.viewport.zw * 2.0 - 1.0;
    vec2 hi = vec2((gl_WorkGroupID.xy + 1u) * uvec2(LUCENT_TILE_SIZE)) * frame.viewport.zw * 2.0 - 1.0;
    vec4 planes[4];
    rectanglePlanes(inverseProjection, lo, hi, planes);
    for (int i = 0; i < 4; ++i) tilePlanes[i] = planes[i];
    tileDepthRange = vec2(-viewPoint(inverseProjection, lo, nearDepth).z, -viewPoint(inverseProjection, lo, farDepth).z);
    vec3 boxMin, boxMax;
    rectangleBox(inverseProjection, lo, hi, tileDepthRange.x, tileDepthRange.y, boxMin, boxMax);
    tileBoxMin = boxMin;
    tileBoxMax = boxMax;
  }
  barrier();
  // 2.5D depth mask: each surface pixel marks its depth cell, so a light between two surfaces of a tile with a
  // depth discontinuity (an edge) can be rejected although it lies inside the tile's depth range.
  bool useMask = (tileOptions & 4u) != 0u;
  if (useMask) {
    if (gl_LocalInvocationIndex == 0u) tileDepthMask = 0u;
    barrier();
    if (surface && tileHasSurface)
      atomicOr(tileDepthMask,
               1u << depthCell(-(frame.view * vec4(position, 1.0)).z, tileDepthRange.x, tileDepthRange.y));
    barrier();
  }
  // 3. Rounds of `capacity` lights: cull them into the shared list, shade from it, go on.
  uint tileIndex = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uint total = 0u, rounds = 0u;
  vec4 planes[4] = vec4[4](tilePlanes[0], tilePlanes[1], tilePlanes[2], tilePlanes[3]);
  for (uint base = 0u; tileHasSurface && base < frame.counts.x; base += capacity) {
    if (gl_LocalInvocationIndex == 0u) tileLightCount = 0u;
    barrier();
    uint end = min(base + capacity, frame.counts.x);
    for (uint i = base + gl_LocalInvocationIndex; i < end; i += threads) {
      vec4 sphere = lightSphere(lights[i]);
      bool touches = sphere.w < 0.0;
      if (!touches) {
        float distanceAlong = -sphere.z;
        touches = distanceAlong + sphere.w >= tileDepthRange.x && distanceAlong - sphere.w <= tileDepthRange.y &&
                  sphereInsidePlanes(sphere, planes);
        if (touches && useMask)
          touches = (sphereDepthMask(sphere, tileDepthRange.x, tileDepthRange.y) & tileDepthMask) != 0u;
        if (touches && (tileOptions & 1u) != 0u) touches = sphereTouchesBox(sphere, tileBoxMin, tileBoxMax);
      }
      if (touches) tileLights[atomicAdd(tileLightCount, 1u)] = i;  // at most `capacity` per round: always fits
    }
    barrier();
    uint listed = tileLightCount;
    if (surface)
      for (uint k = 0u; k < listed; ++k)
        radiance += shadeLight(tileLights[k], position, N, V, albedoOcclusion.rgb, metallic, roughness, shadowSum);
    if (exportStride != 0u)
      for (uint k = gl_LocalInvocationIndex; k < listed && 1u + total + k < exportStride; k += threads)
        tileLists[tileIndex * exportStride + 1u + total + k] = tileLights[k];
    total += listed;
    ++rounds;
    barrier();  // everyone is done with this round's list before the next one overwrites it
  }
  if (gl_LocalInvocationIndex == 0u) {
    if (total > capacity) atomicAdd(cullStats.counters.x, 1u);
    atomicAdd(cullStats.counters.y, total);
    atomicMax(cullStats.counters.z, total);
    if (tileHasSurface) atomicAdd(cullStats.counters.w, 1u);
    if (exportStride != 0u) tileLists[tileIndex * exportStride] = total;
  }
  uint lightCount = total;
#elif defined(LUCENT_LIGHT_GRID)
  uint lightCount = 0u;
  if (surface) {
    uint cell = gridCellOf(pixel, -(frame.view * vec4(position, 1.0)).z);
    radiance += shadeGridCell(cell, position, N, V, albedoOcclusion.rgb, metallic, roughness, shadowSum, lightCount);
  }
#else
  uint lightCount = frame.counts.x;
  if (surface)
    for (uint i = 0u; i < lightCount; ++i)
      radiance += shadeLight(i, position, N, V, albedoOcclusion.rgb, metallic, roughness, shadowSum);
#endif

  if (!inside) return;
  if (!surface) {
    vec3 sky = view == LUCENT_VIEW_FINAL ? backgroundRadiance(vec2(pixel) + 0.5) : vec3(0.0);
    imageStore(hdrImage, pixel, vec4(sky, 1.0));
    return;
  }

  SurfaceTerms terms;
  terms.indirectD = vec4(0.0);
  terms.indirectS = vec3(0.0);
  terms.indirect = vec3(0.0);
  if (frame.indirect.x > 0.0) {
    terms.indirectD = texelFetch(indirectDiffuseTexture, pixel, 0);
    terms.indirectS = texelFetch(indirectSpecularTexture, pixel, 0).rgb;
    terms.indirect = composeIndirect(terms.indirectD, terms.indirectS, N, V, albedoOcclusion.rgb, metallic, roughness,
                                     albedoOcclusion.a);
    radiance += terms.indirect;
  }
  terms.baseColor = albedoOcclusion.rgb;
  terms.occlusion = albedoOcclusion.a;
  terms.N = N;
  terms.roughness = roughness;
  terms.metallic = metallic;
  terms.emissive = emissive;
  terms.depth = depth;
  terms.shadowSum = shadowSum;
  terms.lightCount = lightCount;
  imageStore(hdrImage, pixel, vec4(safeRadiance(debugViewResult(view, radiance, terms)), 1.0));
}
