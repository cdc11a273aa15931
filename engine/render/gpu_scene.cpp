#include "render/gpu_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <tuple>

#include "core/error.h"
#include "core/log.h"
#include "glsl/shared/bindings.h"
#include "platform/gl_info.h"
#include "render/brdf_albedo.h"
#include "render/draw_chunks.h"

namespace lucent {
namespace {

GLint toGl(Wrap wrap) {
  switch (wrap) {
    case Wrap::clampToEdge:
      return GL_CLAMP_TO_EDGE;
    case Wrap::mirroredRepeat:
      return GL_MIRRORED_REPEAT;
    default:
      return GL_REPEAT;
  }
}

void configureSampler(gl::Sampler& sampler, const SamplerDesc& desc) {
  sampler.set(GL_TEXTURE_MAG_FILTER, desc.magFilter == Filter::nearest ? GL_NEAREST : GL_LINEAR);
  GLint minFilter = desc.minFilter == Filter::nearest ? (desc.mipmaps ? GL_NEAREST_MIPMAP_LINEAR : GL_NEAREST)
                                                      : (desc.mipmaps ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  sampler.set(GL_TEXTURE_MIN_FILTER, minFilter);
  sampler.set(GL_TEXTURE_WRAP_S, toGl(desc.wrapS));
  sampler.set(GL_TEXTURE_WRAP_T, toGl(desc.wrapT));
  // Where the driver's anisotropic filter does not bound its work (platform/gl_info.h), isotropic: the compute
  // rasterizer's alpha test on a masked sphere took seconds a fetch on llvmpipe.
  if ((epoxy_has_gl_extension("GL_EXT_texture_filter_anisotropic") || epoxy_gl_version() >= 46) &&
      anisotropicFilteringBounded())
    sampler.setFloat(GL_TEXTURE_MAX_ANISOTROPY_EXT, desc.maxAnisotropy);
}

// `image` halved (2x2 box filter; an odd last row or column is averaged with itself) until both sides fit `limit`.
Image fitTextureLimit(const Image& image, int limit) {
  Image out{image.name, image.width, image.height, {}};
  const std::vector<uint8_t>* from = &image.rgba;  // the first halving reads the image itself: no copy of it
  while (out.width > limit || out.height > limit) {
    int w = std::max(out.width / 2, 1), h = std::max(out.height / 2, 1);
    std::vector<uint8_t> half(static_cast<size_t>(w) * h * 4);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 4; ++c) {
          int sum = 0;
          for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
              int sx = std::min(2 * x + dx, out.width - 1), sy = std::min(2 * y + dy, out.height - 1);
              sum += (*from)[(static_cast<size_t>(sy) * out.width + sx) * 4 + c];
            }
          half[(static_cast<size_t>(y) * w + x) * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
        }
    out.width = w, out.height = h, out.rgba = std::move(half);
    from = &out.rgba;
  }
  return out;
}

gl::Texture solidTexture(const char* label, uint8_t r, uint8_t g, uint8_t b) {
  gl::Texture texture(label, {GL_TEXTURE_2D, GL_RGBA8, 1, 1, 1, 1});
  const uint8_t texel[4] = {r, g, b, 255};
  glTextureSubImage2D(texture.get(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, texel);
  return texture;
}

}  // namespace

GpuScene::GpuScene(const Scene& scene) : scene_(scene) {
  // Geometry. An empty scene still gets one-element buffers so every binding is valid. Large primitives' triangles
  // are reordered into chunks of neighbours (render/draw_chunks.h); a primitive shared by several nodes once.
  std::vector<uint32_t> indices = scene.indices;
  std::vector<std::vector<std::vector<ChunkRange>>> meshChunks(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    for (const Primitive& primitive : scene.meshes[m].primitives)
      meshChunks[m].push_back(chunkPrimitive(scene.vertices, indices, primitive));
  static const Vertex noVertex{};
  static const uint32_t noIndex = 0;
  // The visibility, material and voxelization passes read both as storage blocks (and the vertex colours, a twelfth
  // of the vertices' bytes).
  const uint64_t limit = gl::storageBlockLimit();
  if (!scene.colors.empty() && scene.colors.size() != scene.vertices.size())
    fail("{}: {} vertex colours for {} vertices", scene.name, scene.colors.size(), scene.vertices.size());
  for (auto [what, count, bytes] :
       {std::tuple{"vertices", scene.vertices.size(), scene.vertices.size() * sizeof(Vertex)},
        std::tuple{"indices", indices.size(), indices.size() * sizeof(uint32_t)}})
    if (bytes > limit)
      fail(
          "{}: {} {} take {} MiB, more than this GPU's GL_MAX_SHADER_STORAGE_BLOCK_SIZE ({} MiB) that the passes read "
          "them through",
          scene.name, count, what, bytes >> 20, limit >> 20);
  // Updated only where meshes deform (skins, morph targets).
  vertexBuffer_ = gl::Buffer("scene vertices", std::max<size_t>(scene.vertices.size(), 1) * sizeof(Vertex),
                             scene.vertices.empty() ? &noVertex : scene.vertices.data(),
                             scene.deformedNodes.empty() ? 0 : GL_DYNAMIC_STORAGE_BIT);
  indexBuffer_ = gl::Buffer("scene indices", std::max<size_t>(indices.size(), 1) * sizeof(uint32_t),
                            indices.empty() ? &noIndex : indices.data(), 0);
  // Vertex colours: one per vertex, or where the scene has none one white (for the passes that read them from a
  // storage buffer, lib/vertex_color.glsl).
  static const uint32_t white = 0xffffffffu;
  colorBuffer_ = gl::Buffer("scene vertex colours", std::max<size_t>(scene.colors.size(), 1) * sizeof(uint32_t),
                            scene.colors.empty() ? &white : scene.colors.data(), 0);
  // TEXCOORD_1 where a material reads it, else one (0, 0) (lib/texcoord1.glsl).
  if (!scene.texcoords1.empty() && scene.texcoords1.size() != scene.vertices.size())
    fail("{}: {} TEXCOORD_1 for {} vertices", scene.name, scene.texcoords1.size(), scene.vertices.size());
  static const glm::vec2 noTexcoord{0.0f};
  texcoord1Buffer_ = gl::Buffer("scene TEXCOORD_1", std::max<size_t>(scene.texcoords1.size(), 1) * sizeof(glm::vec2),
                                scene.texcoords1.empty() ? &noTexcoord : scene.texcoords1.data(), 0);
  vertexArray_ = gl::VertexArray("scene vertex array");
  GLuint vao = vertexArray_.get();
  glVertexArrayVertexBuffer(vao, 0, vertexBuffer_.get(), 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao, indexBuffer_.get());
  auto attribute = [&](GLuint location, GLint size, size_t offset) {
    glEnableVertexArrayAttrib(vao, location);
    glVertexArrayAttribFormat(vao, location, size, GL_FLOAT, GL_FALSE, static_cast<GLuint>(offset));
    glVertexArrayAttribBinding(vao, location, 0);
  };
  attribute(LUCENT_ATTR_POSITION, 3, offsetof(Vertex, position));
  attribute(LUCENT_ATTR_NORMAL, 3, offsetof(Vertex, normal));
  attribute(LUCENT_ATTR_TANGENT, 4, offsetof(Vertex, tangent));
  attribute(LUCENT_ATTR_TEXCOORD, 2, offsetof(Vertex, texcoord));
  // Without vertex colours the attribute reads the generic value white (context state; nothing else sets it), with
  // no per-vertex fetch.
  if (scene.colors.empty()) {
    glVertexAttrib4f(LUCENT_ATTR_COLOR, 1.0f, 1.0f, 1.0f, 1.0f);
  } else {
    glVertexArrayVertexBuffer(vao, 1, colorBuffer_.get(), 0, sizeof(uint32_t));
    glEnableVertexArrayAttrib(vao, LUCENT_ATTR_COLOR);
    glVertexArrayAttribFormat(vao, LUCENT_ATTR_COLOR, 4, GL_UNSIGNED_BYTE, GL_TRUE, 0);
    glVertexArrayAttribBinding(vao, LUCENT_ATTR_COLOR, 1);
  }
  if (scene.texcoords1.empty()) {
    glVertexAttrib2f(LUCENT_ATTR_TEXCOORD1, 0.0f, 0.0f);
  } else {
    glVertexArrayVertexBuffer(vao, 2, texcoord1Buffer_.get(), 0, sizeof(glm::vec2));
    glEnableVertexArrayAttrib(vao, LUCENT_ATTR_TEXCOORD1);
    glVertexArrayAttribFormat(vao, LUCENT_ATTR_TEXCOORD1, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao, LUCENT_ATTR_TEXCOORD1, 2);
  }

  // Samplers and textures (only images some material uses, in the colour space that use needs).
  defaultSampler_ = gl::Sampler("default sampler");
  configureSampler(defaultSampler_, SamplerDesc{});
  for (size_t i = 0; i < scene.samplers.size(); ++i) {
    samplers_.emplace_back(fmt::format("sampler {}", i));
    configureSampler(samplers_.back(), scene.samplers[i]);
  }
  white_ = solidTexture("fallback white", 255, 255, 255);
  flatNormal_ = solidTexture("fallback flat normal", 128, 128, 255);
  uploadEnvironment();
  uploadBrdfAlbedo();

  std::vector<gpu::GpuMaterial> materials;
  for (const Material& m : scene.materials) {
    gpu::GpuMaterial g{};
    g.baseColorFactor = m.baseColorFactor;
    g.emissive = glm::vec4(m.emissiveFactor * m.emissiveStrength, m.alphaCutoff);
    g.params = glm::vec4(m.metallic, m.roughness, m.normalScale, m.occlusionStrength);
    const TextureRef* refs[5] = {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion, &m.emissive};
    const bool srgb[5] = {true, false, false, false, true};
    MaterialTextures bound{};
    uint32_t mask = 0, transformed = 0;  // transformed: bit slot its transform, bit 8 + slot it reads TEXCOORD_1
    for (int slot = 0; slot < 5; ++slot) {
      const TextureRef& ref = *refs[slot];
      if (ref.valid()) {
        bound.textures[slot] = texture(ref.image, srgb[slot]);
        mask |= 1u << slot;
      } else {
        bound.textures[slot] = slot == 2 ? flatNormal_.get() : white_.get();
      }
      bound.samplers[slot] =
          ref.sampler >= 0 ? samplers_[static_cast<size_t>(ref.sampler)].get() : defaultSampler_.get();
      g.uvTransform[2 * slot] = glm::vec4(ref.uvRow0, 0.0f);
      g.uvTransform[2 * slot + 1] = glm::vec4(ref.uvRow1, 0.0f);
      if (ref.uvRow0 != glm::vec3(1, 0, 0) || ref.uvRow1 != glm::vec3(0, 1, 0)) transformed |= 1u << slot;
      if (ref.valid() && ref.texCoord == 1) transformed |= 1u << (8 + slot);
    }
    g.flags = glm::uvec4(static_cast<uint32_t>(m.alphaMode), m.doubleSided ? 1u : 0u, mask, transformed);
    materials.push_back(g);
    materialTextures_.push_back(bound);
  }
  if (materials.empty()) {
    gpu::GpuMaterial identity{};
    for (int slot = 0; slot < 5; ++slot)
      identity.uvTransform[2 * slot] = glm::vec4(1, 0, 0, 0),
                               identity.uvTransform[2 * slot + 1] = glm::vec4(0, 1, 0, 0);
    materials.push_back(identity);
  }
  materialBuffer_ = gl::Buffer("materials", materials.size() * sizeof(gpu::GpuMaterial), materials.data(), 0);

  // Draws: one per (mesh node, primitive), sorted by material so texture bindings change least.
  std::vector<gpu::GpuDraw> draws;
  std::vector<const std::vector<ChunkRange>*> drawChunks;  // by drawIndex
  for (int nodeIndex : scene.meshNodes) {
    const Node& node = scene.nodes[static_cast<size_t>(nodeIndex)];
    const auto& primitives = scene.meshes[static_cast<size_t>(node.mesh)].primitives;
    for (size_t p = 0; p < primitives.size(); ++p) {
      const Primitive& primitive = primitives[p];
      drawChunks.push_back(&meshChunks[static_cast<size_t>(node.mesh)][p]);
      gpu::GpuDraw d{};
      d.model = node.world;
      d.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(node.world)));
      d.indices =
          glm::uvec4(static_cast<uint32_t>(primitive.material), primitive.firstIndex, primitive.firstVertex, 0u);
      draws_.push_back(DrawItem{static_cast<uint32_t>(draws.size()), primitive.firstIndex, primitive.indexCount,
                                primitive.firstVertex, primitive.material,
                                scene.materials[static_cast<size_t>(primitive.material)].doubleSided, nodeIndex,
                                primitive.bounds, transformBounds(primitive.bounds, node.world), node.world});
      draws.push_back(d);
    }
  }
  std::stable_sort(draws_.begin(), draws_.end(),
                   [](const DrawItem& a, const DrawItem& b) { return a.material < b.material; });
  for (size_t i = 0; i < draws_.size(); ++i) {
    DrawItem& item = draws_[i];
    item.firstChunk = static_cast<uint32_t>(chunks_.size());
    const glm::mat4& world = scene.nodes[static_cast<size_t>(item.node)].world;
    for (const ChunkRange& range : *drawChunks[item.drawIndex])
      chunks_.push_back(DrawChunk{static_cast<uint32_t>(i), range.firstTriangle, range.triangleCount, range.bounds,
                                  transformBounds(range.bounds, world)});
    item.chunkCount = static_cast<uint32_t>(chunks_.size()) - item.firstChunk;
  }
  if (draws.empty()) draws.push_back(gpu::GpuDraw{});
  drawBuffer_ = gl::Buffer("draws", draws.size() * sizeof(gpu::GpuDraw), draws.data(), GL_DYNAMIC_STORAGE_BIT);
}

GLuint GpuScene::texture(int image, bool srgb) {
  auto key = std::make_pair(image, srgb);
  if (auto it = textures_.find(key); it != textures_.end()) return it->second.get();
  const Image* source = &scene_.images[static_cast<size_t>(image)];
  // A texture larger than the driver allows would fail glTexStorage2D: it is halved until it fits, with a warning.
  GLint limit = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  Image fitted;
  if (source->width > limit || source->height > limit) {
    fitted = fitTextureLimit(*source, limit);
    log(LogLevel::warning, "{}: image {} '{}' is {}x{}, larger than this GPU's texture limit of {}; using {}x{}",
        scene_.source, image, source->name, source->width, source->height, limit, fitted.width, fitted.height);
    source = &fitted;
  }
  gl::TextureDesc desc{GL_TEXTURE_2D,
                       static_cast<GLenum>(srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8),
                       source->width,
                       source->height,
                       1,
                       gl::mipLevelCount(source->width, source->height)};
  gl::Texture texture(fmt::format("image {} '{}'{}", image, source->name, srgb ? " (sRGB)" : ""), desc);
  glTextureSubImage2D(texture.get(), 0, 0, 0, source->width, source->height, GL_RGBA, GL_UNSIGNED_BYTE,
                      source->rgba.data());
  glGenerateTextureMipmap(texture.get());
  GLuint name = texture.get();
  textures_.emplace(key, std::move(texture));
  return name;
}

Bounds GpuScene::setNodeWorld(int node, const glm::mat4& world) {
  Bounds moved;
  for (DrawItem& draw : draws_) {
    if (draw.node != node) continue;
    moved.extend(draw.worldBounds);
    draw.worldBounds = transformBounds(draw.localBounds, world);
    draw.world = world;
    moved.extend(draw.worldBounds);
    for (uint32_t c = draw.firstChunk; c < draw.firstChunk + draw.chunkCount; ++c)
      chunks_[c].worldBounds = transformBounds(chunks_[c].localBounds, world);
    gpu::GpuDraw d{};
    d.model = world;
    d.normalMatrix = glm::mat4(glm::inverseTranspose(glm::mat3(world)));
    d.indices = glm::uvec4(static_cast<uint32_t>(draw.material), draw.firstIndex, draw.baseVertex, 0u);
    drawBuffer_.update(&d, sizeof(d), draw.drawIndex * sizeof(gpu::GpuDraw));
  }
  return moved;
}

Bounds GpuScene::updateNodeVertices(int node) {
  const Mesh& mesh = scene_.meshes[static_cast<size_t>(scene_.nodes[static_cast<size_t>(node)].mesh)];
  for (const Primitive& p : mesh.primitives)
    vertexBuffer_.update(&scene_.vertices[p.firstVertex], p.vertexCount * sizeof(Vertex),
                         p.firstVertex * sizeof(Vertex));
  Bounds moved;
  for (DrawItem& draw : draws_) {
    if (draw.node != node) continue;
    for (const Primitive& p : mesh.primitives)
      if (p.firstVertex == draw.baseVertex && p.firstIndex == draw.firstIndex) draw.localBounds = p.bounds;
    moved.extend(draw.worldBounds);
    draw.worldBounds = transformBounds(draw.localBounds, draw.world);
    moved.extend(draw.worldBounds);
    for (uint32_t c = draw.firstChunk; c < draw.firstChunk + draw.chunkCount; ++c) {
      chunks_[c].localBounds = draw.localBounds;
      chunks_[c].worldBounds = draw.worldBounds;
    }
  }
  return moved;
}

size_t GpuScene::textureBytes() const {
  size_t bytes = white_.bytes() + flatNormal_.bytes() + environment_.bytes() + brdfAlbedo_.bytes();
  for (const auto& [key, texture] : textures_) bytes += texture.bytes();
  return bytes;
}

size_t GpuScene::drawAll(GLuint program, bool cullBackFaces, const std::function<bool(const DrawItem&)>& skip) const {
  std::vector<const DrawItem*> items;
  items.reserve(draws_.size());
  for (const DrawItem& draw : draws_)
    if (!skip || !skip(draw)) items.push_back(&draw);
  return drawItems(program, cullBackFaces, items);
}

size_t GpuScene::drawItems(GLuint program, bool cullBackFaces, const std::vector<const DrawItem*>& items) const {
  glUseProgram(program);
  glBindVertexArray(vertexArray_.get());
  int boundMaterial = -1;
  for (const DrawItem* draw : items) {
    if (draw->material != boundMaterial) bindMaterial(boundMaterial = draw->material);
    if (cullBackFaces && !draw->doubleSided)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    glProgramUniform1ui(program, LUCENT_LOC_DRAW_INDEX, draw->drawIndex);
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(draw->indexCount), GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(static_cast<uintptr_t>(draw->firstIndex) * sizeof(uint32_t)),
                             static_cast<GLint>(draw->baseVertex));
  }
  glDisable(GL_CULL_FACE);
  return items.size();
}

size_t GpuScene::drawFromCamera(GLuint program, bool cullBackFaces, const CameraDraw& view,
                                const std::function<bool(const DrawItem&)>& skip) const {
  Frustum frustum = Frustum::fromViewProjection(view.viewProjection);
  bool orthographic = view.cameraPosition.w != 0.0f;
  std::vector<std::pair<float, const DrawChunk*>> visible;
  for (const DrawItem& item : draws_) {
    if (skip && skip(item)) continue;
    for (uint32_t c = item.firstChunk; c < item.firstChunk + item.chunkCount; ++c) {
      const DrawChunk& chunk = chunks_[c];
      if (view.frustumCulling && frustum.excludes(chunk.worldBounds)) continue;
      float key =
          view.frontToBack ? viewDistance(chunk.worldBounds, glm::vec3(view.cameraPosition), orthographic) : 0.0f;
      visible.emplace_back(key, &chunk);
    }
  }
  if (view.frontToBack)
    std::stable_sort(visible.begin(), visible.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  glUseProgram(program);
  glBindVertexArray(vertexArray_.get());
  int boundMaterial = -1;
  for (const auto& [key, chunk] : visible) {
    const DrawItem& draw = draws_[chunk->item];
    if (draw.material != boundMaterial) bindMaterial(boundMaterial = draw.material);
    if (cullBackFaces && !draw.doubleSided)
      glEnable(GL_CULL_FACE);
    else
      glDisable(GL_CULL_FACE);
    glProgramUniform1ui(program, LUCENT_LOC_DRAW_INDEX, draw.drawIndex);
    if (view.triangleOffsetLocation >= 0)
      glProgramUniform1ui(program, view.triangleOffsetLocation, chunk->firstTriangle);
    size_t firstIndex = draw.firstIndex + 3 * static_cast<size_t>(chunk->firstTriangle);
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(3 * chunk->triangleCount), GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(firstIndex * sizeof(uint32_t)),
                             static_cast<GLint>(draw.baseVertex));
  }
  glDisable(GL_CULL_FACE);
  return visible.size();
}

void GpuScene::uploadEnvironment() {
  environmentSampler_ = gl::Sampler("environment sampler");
  environmentSampler_.set(GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  environmentSampler_.set(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  environmentSampler_.set(GL_TEXTURE_WRAP_S, GL_REPEAT);  // around in longitude
  environmentSampler_.set(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  const Environment& e = scene_.environment;
  if (!e.present()) {
    environment_ = gl::Texture("environment (none)", {GL_TEXTURE_2D, GL_RGBA16F, 1, 1, 1, 1});
    const float black[3] = {0.0f, 0.0f, 0.0f};
    glTextureSubImage2D(environment_.get(), 0, 0, 0, 1, 1, GL_RGB, GL_FLOAT, black);
    return;
  }
  GLint limit = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  if (e.width > limit || e.height > limit)
    fail("{}: the environment map's {} x {} texels are more than this GPU's textures hold (GL_MAX_TEXTURE_SIZE {})",
         e.name, e.width, e.height, limit);
  // Half floats hold radiance up to 65504; a brighter texel (a sun) needs full floats.
  float brightest = e.rgb.empty() ? 0.0f : *std::max_element(e.rgb.begin(), e.rgb.end());
  GLenum format = brightest <= 65504.0f ? GL_RGBA16F : GL_RGBA32F;
  environment_ = gl::Texture(fmt::format("environment {}", e.name),
                             {GL_TEXTURE_2D, format, e.width, e.height, 1, gl::mipLevelCount(e.width, e.height)});
  glTextureSubImage2D(environment_.get(), 0, 0, 0, e.width, e.height, GL_RGB, GL_FLOAT, e.rgb.data());
  glGenerateTextureMipmap(environment_.get());
}

void GpuScene::bindEnvironment() const {
  glBindTextureUnit(LUCENT_TEX_ENVIRONMENT, environment_.get());
  glBindSampler(LUCENT_TEX_ENVIRONMENT, environmentSampler_.get());
}

void GpuScene::uploadBrdfAlbedo() {
  constexpr int n = LUCENT_BRDF_TABLE_SIZE;
  brdfAlbedo_ = gl::Texture("BRDF albedo table", {GL_TEXTURE_2D, GL_RGBA16F, n, n, 1, 1});
  glTextureSubImage2D(brdfAlbedo_.get(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, brdfAlbedoTable().data());
  brdfAlbedoSampler_ = gl::Sampler("BRDF albedo sampler");
  brdfAlbedoSampler_.set(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  brdfAlbedoSampler_.set(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  brdfAlbedoSampler_.set(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  brdfAlbedoSampler_.set(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void GpuScene::bindBrdfAlbedo() const {
  glBindTextureUnit(LUCENT_TEX_BRDF_ALBEDO, brdfAlbedo_.get());
  glBindSampler(LUCENT_TEX_BRDF_ALBEDO, brdfAlbedoSampler_.get());
}

void GpuScene::bindMaterial(int material) const {
  const MaterialTextures& bound = materialTextures_[static_cast<size_t>(material)];
  glBindTextures(LUCENT_TEX_BASE_COLOR, 5, bound.textures);
  glBindSamplers(LUCENT_TEX_BASE_COLOR, 5, bound.samplers);
}

}  // namespace lucent
