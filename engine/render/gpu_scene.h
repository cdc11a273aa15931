// The scene on the GPU: one vertex and one index buffer, a texture per (image, colour space) actually used, samplers,
// and the draw, material and light storage buffers. Built once per scene; lights can be re-uploaded alone.
#pragma once

#include <functional>
#include <map>
#include <vector>

#include "gl/resources.h"
#include "glsl/shared/types.h"
#include "scene/scene.h"

namespace lucent {

struct DrawItem {
  uint32_t drawIndex;  // into the draws SSBO
  uint32_t firstIndex, indexCount, baseVertex;
  int material;
  bool doubleSided;
  int node;                                 // the scene node that draws it
  Bounds localBounds;                       // object space
  Bounds worldBounds;                       // at the node's current transform
  glm::mat4 world{1.0f};                    // the node's current transform
  uint32_t firstChunk = 0, chunkCount = 0;  // its chunks in GpuScene::chunks() (render/draw_chunks.h)
};

// A run of neighbouring triangles of one draw item: what camera passes cull and sort (render/draw_chunks.h).
struct DrawChunk {
  uint32_t item;           // into GpuScene::draws()
  uint32_t firstTriangle;  // within the draw item
  uint32_t triangleCount;
  Bounds localBounds, worldBounds;
};

// How a camera pass draws the scene's chunks.
struct CameraDraw {
  glm::mat4 viewProjection{1.0f};
  glm::vec4 cameraPosition{0.0f};  // FrameUniforms::cameraPosition: w 0 perspective eye, w 1 orthographic direction
  bool frustumCulling = true;      // leave out chunks outside the view frustum
  bool frontToBack = true;         // draw nearer chunks first (else in draw-item order)
  // The program's uniform location for the chunk's first triangle within its draw (gl_PrimitiveID restarts at each
  // draw call), or -1 when the program has none.
  GLint triangleOffsetLocation = -1;
};

struct MaterialTextures {
  GLuint textures[5];  // base colour, metallic-roughness, normal, occlusion, emissive (fallbacks when absent)
  GLuint samplers[5];
};

class GpuScene {
 public:
  explicit GpuScene(const Scene& scene);

  const Scene& scene() const { return scene_; }
  GLuint vertexArray() const { return vertexArray_.get(); }
  const std::vector<DrawItem>& draws() const { return draws_; }
  const MaterialTextures& materialTextures(int material) const {
    return materialTextures_[static_cast<size_t>(material)];
  }
  const gl::Buffer& drawBuffer() const { return drawBuffer_; }
  const gl::Buffer& materialBuffer() const { return materialBuffer_; }
  size_t materialCount() const { return materialTextures_.size(); }  // GpuMaterial entries (at least 1)
  const gl::Buffer& vertexBuffer() const { return vertexBuffer_; }   // Vertex array (the compute voxelizer reads it)
  const gl::Buffer& indexBuffer() const { return indexBuffer_; }
  const gl::Buffer& colorBuffer() const { return colorBuffer_; }  // Scene::colors, or one white (lib/vertex_color.glsl)
  // Scene::texcoords1, or one (0, 0) (lib/texcoord1.glsl)
  const gl::Buffer& texcoord1Buffer() const { return texcoord1Buffer_; }

  size_t geometryBytes() const {
    return vertexBuffer_.bytes() + indexBuffer_.bytes() + colorBuffer_.bytes() + texcoord1Buffer_.bytes();
  }
  size_t textureBytes() const;
  size_t bufferBytes() const { return drawBuffer_.bytes() + materialBuffer_.bytes(); }

  void bindMaterial(int material) const;  // textures and samplers on the LUCENT_TEX_* material units
  // The environment map (mipmapped; a 1x1 black texture when the scene has none) on LUCENT_TEX_ENVIRONMENT.
  void bindEnvironment() const;
  size_t environmentBytes() const { return environment_.bytes(); }
  // The BRDF's directional albedo table (render/brdf_albedo.h) on LUCENT_TEX_BRDF_ALBEDO, for the passes that compose
  // cone-traced light.
  void bindBrdfAlbedo() const;
  // Draws every draw item with `program` (bound here, with the scene's vertex array), binding each material's
  // textures and setting LUCENT_LOC_DRAW_INDEX. cullBackFaces: cull single-sided materials' back faces (double-sided
  // ones never are). skip: draws for which it returns true are left out. Returns the number of draws issued.
  size_t drawAll(GLuint program, bool cullBackFaces, const std::function<bool(const DrawItem&)>& skip = {}) const;
  // The same for the given draws, in the given order (transparent surfaces, sorted).
  size_t drawItems(GLuint program, bool cullBackFaces, const std::vector<const DrawItem*>& items) const;
  // Draws the chunks of every draw item not skipped, culled and ordered as `view` says (camera passes: visibility
  // buffer, depth pre-pass, G-buffer, forward). Returns the number of chunks drawn.
  size_t drawFromCamera(GLuint program, bool cullBackFaces, const CameraDraw& view,
                        const std::function<bool(const DrawItem&)>& skip = {}) const;
  const std::vector<DrawChunk>& chunks() const { return chunks_; }
  // Moves a mesh node: updates its draws' transforms on the GPU; returns the world bounds before and after the move.
  Bounds setNodeWorld(int node, const glm::mat4& world);
  // A deformed node's vertices changed in the scene (Scene::deformedNodes: posed by scene/animation.h): uploads them
  // and takes its draws' bounds from its primitives' (its chunks take the whole draw's: the triangles move within
  // it). Returns the world bounds before and after.
  Bounds updateNodeVertices(int node);

 private:
  GLuint texture(int image, bool srgb);
  void uploadEnvironment();
  void uploadBrdfAlbedo();

  const Scene& scene_;
  gl::Buffer vertexBuffer_, indexBuffer_, colorBuffer_, texcoord1Buffer_, drawBuffer_, materialBuffer_;
  gl::VertexArray vertexArray_;
  std::map<std::pair<int, bool>, gl::Texture> textures_;
  gl::Texture white_, flatNormal_;
  gl::Texture environment_;
  gl::Sampler environmentSampler_;
  gl::Texture brdfAlbedo_;
  gl::Sampler brdfAlbedoSampler_;
  std::vector<gl::Sampler> samplers_;
  gl::Sampler defaultSampler_;
  std::vector<MaterialTextures> materialTextures_;
  std::vector<DrawItem> draws_;
  std::vector<DrawChunk> chunks_;
};

}  // namespace lucent
