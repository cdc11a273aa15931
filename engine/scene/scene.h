// Lucent's scene model: what the renderer (and later the reference tracer) consume. Plain data, no GL. One vertex
// and one index array for the whole scene; primitives index into them. World transforms are resolved at load.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace lucent {

struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x; }
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  void extend(const Bounds& b) {
    if (!b.empty()) extend(b.min), extend(b.max);
  }
  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 extent() const { return max - min; }
};
Bounds transformBounds(const Bounds& local, const glm::mat4& transform);

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec4 tangent;  // xyz tangent, w bitangent sign (glTF convention)
  glm::vec2 texcoord;
};
static_assert(sizeof(Vertex) == 48);

// Decoded texture data, always 8-bit RGBA (what the GPU samples and the reference tracer reads).
struct Image {
  std::string name;
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

enum class Filter { nearest, linear };
enum class Wrap { repeat, clampToEdge, mirroredRepeat };

// Texel i of a row of n under the wrap mode (GL's rules for integer texel coordinates).
inline int wrapTexel(int i, int n, Wrap wrap) {
  switch (wrap) {
    case Wrap::clampToEdge:
      return i < 0 ? 0 : (i >= n ? n - 1 : i);
    case Wrap::mirroredRepeat: {
      int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      return m < n ? m : 2 * n - 1 - m;
    }
    default:
      return ((i % n) + n) % n;
  }
}
struct SamplerDesc {
  Filter magFilter = Filter::linear;
  Filter minFilter = Filter::linear;
  bool mipmaps = true;
  Wrap wrapS = Wrap::repeat, wrapT = Wrap::repeat;
  float maxAnisotropy = 8.0f;  // Lucent's choice for every texture (glTF samplers carry none); 1 = isotropic
};

struct TextureRef {
  int image = -1;    // index into Scene::images, -1 = none
  int sampler = -1;  // index into Scene::samplers, -1 = default (linear, mipmapped, repeat)
  // KHR_texture_transform: the texture is read at (dot(uvRow0, (u, v, 1)), dot(uvRow1, (u, v, 1))), the rows of
  // translation * rotation * scale; the identity without the extension.
  glm::vec3 uvRow0{1.0f, 0.0f, 0.0f}, uvRow1{0.0f, 1.0f, 0.0f};
  int texCoord = 0;  // the texture coordinate set it reads: 0 (TEXCOORD_0) or 1 (TEXCOORD_1, Scene::texcoords1)
  bool valid() const { return image >= 0; }
  glm::vec2 transformUv(glm::vec2 uv) const {
    return {glm::dot(uvRow0, glm::vec3(uv, 1.0f)), glm::dot(uvRow1, glm::vec3(uv, 1.0f))};
  }
};

enum class AlphaMode { opaque, mask, blend };

struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};
  glm::vec3 emissiveFactor{0.0f};
  float emissiveStrength = 1.0f;  // KHR_materials_emissive_strength
  float metallic = 1.0f, roughness = 1.0f;
  float normalScale = 1.0f, occlusionStrength = 1.0f;
  AlphaMode alphaMode = AlphaMode::opaque;
  float alphaCutoff = 0.5f;
  bool doubleSided = false;
  TextureRef baseColor, metallicRoughness, normal, occlusion, emissive;
  bool emits() const {
    return emissiveStrength * glm::max(emissiveFactor.x, glm::max(emissiveFactor.y, emissiveFactor.z)) > 0.0f;
  }
};

struct Primitive {
  uint32_t firstIndex = 0, indexCount = 0;    // into Scene::indices
  uint32_t firstVertex = 0, vertexCount = 0;  // indices are relative to firstVertex
  int material = -1;  // -1: the glTF default material (Scene::materials has it appended when needed)
  Bounds bounds;      // object space (of the vertices as they stand: posed, for a skinned or morphed mesh)
  // Morph targets: targetCount blocks of vertexCount deltas each in Scene::morphDeltas, from firstDelta.
  uint32_t firstDelta = 0, targetCount = 0;
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<float> weights;  // the morph targets' default weights (zeros when the file gives none)
};

// A morph target's displacement of one vertex.
struct MorphDelta {
  glm::vec3 position{0.0f}, normal{0.0f};
};

// A vertex's joints (indices into its skin's joint list) and their weights, which sum to 1 (all zero: not skinned).
struct SkinVertex {
  glm::uvec4 joints{0u};
  glm::vec4 weights{0.0f};
};

// A glTF skin: the joint nodes and the inverse bind matrices that take the mesh into each joint's space.
struct Skin {
  std::string name;
  std::vector<int> joints;
  std::vector<glm::mat4> inverseBind;  // one per joint
};

struct Camera {
  std::string name;
  bool perspective = true;
  float yfov = 0.8f;         // radians (perspective)
  float aspectRatio = 0.0f;  // 0: use the viewport's
  float znear = 0.05f;
  float zfar = 0.0f;               // 0: infinite (perspective only)
  float xmag = 1.0f, ymag = 1.0f;  // half extents (orthographic)
};

enum class LightType { directional, point, spot };
struct Light {
  std::string name;
  LightType type = LightType::point;
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // candela (point, spot) or lux (directional), used as radiometric units as given
  float range = 0.0f;      // metres; 0 = infinite
  float innerConeAngle = 0.0f, outerConeAngle = 0.7853982f;  // radians
};

struct Node {
  std::string name;
  int parent = -1;
  std::vector<int> children;
  glm::mat4 local{1.0f};
  glm::mat4 world{1.0f};
  // The local transform's parts, local = T * R * S, for animation to replace one of them (glTF animates only nodes
  // given by TRS; a node given by a matrix keeps these at the identity and is not animated). Rotation: x, y, z, w.
  glm::vec3 translation{0.0f};
  glm::vec4 rotation{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec3 scale{1.0f};
  int mesh = -1, camera = -1, light = -1;
  int skin = -1;               // Scene::skins; a skinned node's mesh is its own (the loader copies a shared one)
  std::vector<float> weights;  // morph target weights in place of its mesh's (empty: the mesh's)
  bool dynamic = false;  // moves at run time: glTF extras {"dynamic": true}, or the target of an animation channel
};

// A glTF animation (glTF 2.0, 3.11): channels that move nodes' translation, rotation or scale over time. Morph target
// weights are not read (the loader warns). Values hold x, y, z (w unused) or a rotation's x, y, z, w.
enum class AnimationPath { translation, rotation, scale, weights };
enum class Interpolation { step, linear, cubicSpline };
struct AnimationChannel {
  int node = -1;
  AnimationPath path = AnimationPath::translation;
  Interpolation interpolation = Interpolation::linear;
  std::vector<float> times;       // seconds, strictly increasing, at least one
  std::vector<glm::vec4> values;  // one per time; cubicSpline: three (in-tangent, value, out-tangent)
  // path weights: the node's morph target weights, `weightCount` per value (in `weights`; `values` is empty)
  std::vector<float> weights;
  size_t weightCount = 0;
};
struct Animation {
  std::string name;
  std::vector<AnimationChannel> channels;
  float start = 0.0f, end = 0.0f;  // the first and last key time of any channel
};

// Light arriving from every direction at infinity (glsl/shared/environment.h: the equirectangular mapping): what
// rays and cones that leave the scene see, and the background. Not part of a glTF file: the user names one
// (`--environment FILE`). Empty (width 0) when there is none; then render.background is the light from outside.
struct Environment {
  std::string name;  // the file it came from
  int width = 0, height = 0;
  std::vector<float> rgb;  // linear radiance (W/sr/m^2 per channel), 3 floats per texel, row 0 straight up
  bool present() const { return width > 0; }
};

struct Scene {
  std::string name;    // file stem, used for output names
  std::string source;  // the file it came from ("<built-in>" for the default scene)
  std::vector<Vertex> vertices;
  // COLOR_0 per vertex (linear RGBA8, red in the low byte; white where a primitive has none), which multiplies the
  // material's base colour; empty when no primitive has vertex colours (then nothing is stored or uploaded).
  std::vector<uint32_t> colors;
  // TEXCOORD_1 per vertex ((0, 0) where a primitive has none); empty unless a material reads it (TextureRef::texCoord).
  std::vector<glm::vec2> texcoords1;
  std::vector<uint32_t> indices;
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Image> images;
  std::vector<SamplerDesc> samplers;
  std::vector<Camera> cameras;
  std::vector<Light> lights;
  std::vector<Node> nodes;
  std::vector<int> roots;  // nodes of the displayed glTF scene
  std::vector<Animation> animations;
  std::vector<Skin> skins;
  // Meshes that deform (skinned, or with morph targets): `vertices` holds them posed (in their node's space), and
  // restVertices as the file gives them, with skinning (per vertex, zero weights elsewhere) and morphDeltas.
  // All three are empty in a scene where nothing deforms.
  std::vector<Vertex> restVertices;
  std::vector<SkinVertex> skinning;
  std::vector<MorphDelta> morphDeltas;
  std::vector<int> deformedNodes;  // mesh nodes with a skin or morph targets
  Bounds bounds;  // world space, over every drawn primitive at rest and at every key time of every animation
  Environment environment;

  // Nodes (of the displayed scene's hierarchy) that carry a mesh / camera / light, in traversal order.
  std::vector<int> meshNodes, cameraNodes, lightNodes;
  size_t triangleCount() const;
};

// Calls f(a, b, c) with each triangle of the indices [firstIndex, firstIndex + indexCount) (relative to baseVertex),
// its corners mapped by `world`.
template <class F>
void forEachTriangle(const Scene& scene, uint32_t firstIndex, uint32_t indexCount, uint32_t baseVertex,
                     const glm::mat4& world, F&& f) {
  for (uint32_t i = 0; i + 2 < indexCount; i += 3) {
    glm::vec3 p[3];
    for (uint32_t k = 0; k < 3; ++k) {
      uint32_t vertex = baseVertex + scene.indices[firstIndex + i + k];
      p[k] = glm::vec3(world * glm::vec4(scene.vertices[vertex].position, 1.0f));
    }
    f(p[0], p[1], p[2]);
  }
}

}  // namespace lucent
