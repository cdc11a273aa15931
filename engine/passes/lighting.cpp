#include "passes/lighting.h"

#include <algorithm>

#include <fmt/format.h>

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/frame_graph.h"
#include "render/lights.h"

namespace lucent {

namespace {

gl::ProgramDesc tiledProgram(int tileSize, int capacity) {
  return {fmt::format("tiled lighting {}px {}", tileSize, capacity),
          {"passes/lighting.comp"},
          {variant::tiled, {variant::tileSize, tileSize}, {variant::tileCapacity, capacity}}};
}

}  // namespace

std::vector<gl::ProgramDesc> LightingPass::programs() const {
  std::vector<gl::ProgramDesc> out = {{"deferred lighting", {"passes/lighting.comp"}, {}},
                                      {"clustered deferred lighting", {"passes/lighting.comp"}, {variant::lightGrid}}};
  // Tile sizes of lights.tileSize, capacities at the ends of lights.tileCapacity's range and its default.
  for (int tile : {8, 16, 32})
    for (int capacity : {16, 512, 4096}) out.push_back(tiledProgram(tile, capacity));
  return out;
}

LightingPass::LightingPass() : bruteForce_(programs()[0]), clustered_(programs()[1]) {
  gpu::LightCullStats zero{};
  stats_ = gl::Buffer("light culling stats", sizeof(zero), &zero);
}

void LightingPass::declare(PassBuilder& b, const Frame& frame) const {
  b.read(Res::camera);
  b.read(Res::lights);
  for (Res r : {Res::gbufferAlbedo, Res::gbufferNormal, Res::gbufferEmissive, Res::depth}) b.read(r);
  if (hasShadowMaps(frame)) b.read(Res::shadowMaps);
  if (tracesCones(frame)) b.read(Res::indirectDiffuse), b.read(Res::indirectSpecular);
  if (frame.grid) b.read(Res::gridList);
  b.create(Res::hdr, hdrDesc(frame));
}

std::vector<MemoryEntry> LightingPass::memory() const {
  return {{"tiled lighting: statistics and exported tile lists", stats_.bytes() + lists_.bytes()}};
}

void LightingPass::execute(Frame& frame) {
  const FrameResources& r = frame.resources;
  const GLuint textures[4] = {r.texture(Res::gbufferAlbedo).get(), r.texture(Res::gbufferNormal).get(),
                              r.texture(Res::gbufferEmissive).get(), r.texture(Res::depth).get()};
  glBindTextures(LUCENT_TEX_GBUFFER_ALBEDO, 4, textures);
  const GLuint noSamplers[4] = {0, 0, 0, 0};
  glBindSamplers(LUCENT_TEX_GBUFFER_ALBEDO, 4, noSamplers);
  glBindImageTexture(LUCENT_IMG_HDR, r.texture(Res::hdr).get(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
  bindShadowMaps(frame);
  bindIndirectLight(frame);
  frame.scene.bindEnvironment();  // sky pixels
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  const LightSettings& s = frame.settings.lights;
  GLuint width = static_cast<GLuint>(frame.width), height = static_cast<GLuint>(frame.height);
  // Tiled culling only where it can reject a light: with only directional and unbounded lights every tile's list is
  // every light, and building it is pure cost (Sponza's sun at 1080p on an H100: 0.41 ms tiled, 0.13 brute force,
  // docs/HISTORY.md). The image is the same.
  tiledLastFrame_ = s.culling == LightCulling::tiled && (frame.boundedLights > 0 || tileAlways_);
  if (!tiledLastFrame_) {
    (s.culling == LightCulling::clustered ? clustered_ : bruteForce_).use();
    glDispatchCompute((width + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP,
                      (height + LUCENT_LIGHTING_GROUP - 1) / LUCENT_LIGHTING_GROUP, 1);
  } else {
    auto key = std::make_pair(s.tileSize, s.tileCapacity);
    auto it = tiled_.find(key);
    if (it == tiled_.end()) it = tiled_.emplace(key, gl::Program(tiledProgram(s.tileSize, s.tileCapacity))).first;
    GLuint tile = static_cast<GLuint>(s.tileSize);
    GLuint tilesX = (width + tile - 1) / tile, tilesY = (height + tile - 1) / tile;
    gpu::LightCullStats zero{};
    stats_.update(&zero, sizeof(zero));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_LIGHT_CULL_STATS, stats_.get());
    GLuint stride = exportLists_ ? frame.uniforms.counts.x + 1u : 0u;
    size_t listBytes = std::max<size_t>(static_cast<size_t>(tilesX) * tilesY * stride * 4, 4);
    if (lists_.bytes() != listBytes)
      lists_ = gl::Buffer(exportLists_ ? "tile lists (tests)" : "tile lists (unused)", listBytes);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, LUCENT_SSBO_TILE_LISTS, lists_.get());
    glProgramUniform1ui(it->second.get(), LUCENT_LOC_EXPORT_TILE_LISTS, stride);
    glProgramUniform1ui(it->second.get(), LUCENT_LOC_TILE_OPTIONS,
                        (s.boxTest ? 1u : 0u) | (s.depthReduction ? 2u : 0u) | (s.depthMask ? 4u : 0u));
    it->second.use();
    glDispatchCompute(tilesX, tilesY, 1);
  }
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

gpu::LightCullStats LightingPass::stats() const {
  gpu::LightCullStats out{};
  glGetNamedBufferSubData(stats_.get(), 0, sizeof(out), &out);
  return out;
}

std::vector<uint32_t> LightingPass::tileLists() const {
  std::vector<uint32_t> out(lists_.bytes() / 4);
  if (!out.empty()) glGetNamedBufferSubData(lists_.get(), 0, static_cast<GLsizeiptr>(lists_.bytes()), out.data());
  return out;
}

}  // namespace lucent
