#include "scene/gltf_loader.h"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <sstream>

#include "core/error.h"
#include "core/file.h"
#include "core/log.h"
#include "embedded/embedded.h"
#include "scene/animation.h"
#include "scene/environment.h"
#include "scene/gltf_compression.h"
#include "scene/gltf_schema.h"
#include "scene/image_io.h"

namespace lucent {
namespace {

// Cameras narrower than this (radians, or metres of orthographic half-width) are refused: they cannot resolve an
// image in float precision, and a file that asks for one is broken.
constexpr float kMinFieldOfView = 1e-4f;
constexpr float kMinMagnification = 1e-6f;

// Quoted input in a message is cut to this many characters (a data uri can be hundreds of megabytes).
constexpr size_t kQuotedLength = 80;
constexpr uint32_t kOpaqueWhite = 0xffffffffu;  // a vertex colour that changes nothing

std::string shortened(const std::string& text) {
  if (text.size() <= kQuotedLength) return text;
  return fmt::format("{}... ({} characters)", text.substr(0, kQuotedLength), text.size());
}

// Extensions Lucent implements; a file that requires any other is refused (glTF 2.0, 3.12).
const std::set<std::string> kSupportedExtensions = {"KHR_lights_punctual",       "KHR_materials_emissive_strength",
                                                    "KHR_materials_unlit",       "KHR_materials_pbrSpecularGlossiness",
                                                    "KHR_mesh_quantization",     "EXT_mesh_gpu_instancing",
                                                    "KHR_texture_transform",     "EXT_meshopt_compression",
                                                    "KHR_draco_mesh_compression"};

// KHR_materials_pbrSpecularGlossiness's diffuse colour, specular F0 and glossiness as the metallic-roughness model's
// base colour, metallic and roughness (glTF 2.0 Appendix B): that model's diffuse colour is b (1 - m) and its F0 is
// 0.04 (1 - m) + b m. One metallic per texel matches both in brightness D (diffuse) and S (specular, their largest
// channels): D / (1 - m) m + 0.04 (1 - m) = S, i.e. 0.04 m^2 + (D + S - 0.08) m + 0.04 - S = 0, whose root in [0, 1]
// is exact at both ends (S <= 0.04: a dielectric, m = 0; D = 0: a metal, m = 1). The base colour is the diffuse
// match diffuse / (1 - m) and the specular match (F0 - 0.04 (1 - m)) / m, weighted by each lobe's share, 1 - m and
// m. Roughness is 1 - glossiness.
struct MetalRough {
  glm::vec3 baseColor;
  float metallic, roughness;
};
MetalRough fromSpecularGlossiness(glm::vec3 diffuse, glm::vec3 specular, float glossiness) {
  const float dielectric = 0.04f;
  float d = glm::max(diffuse.x, glm::max(diffuse.y, diffuse.z));
  float sMax = glm::max(specular.x, glm::max(specular.y, specular.z));
  float m = 0.0f;
  if (sMax > dielectric) {
    float b = d + sMax - 2.0f * dielectric, c = dielectric - sMax;
    m = glm::clamp((-b + std::sqrt(glm::max(b * b - 4.0f * dielectric * c, 0.0f))) / (2.0f * dielectric), 0.0f, 1.0f);
  }
  glm::vec3 fromDiffuse = m < 1.0f ? diffuse / (1.0f - m) : glm::vec3(0.0f);
  glm::vec3 fromSpecular = m > 0.0f ? (specular - dielectric * (1.0f - m)) / m : glm::vec3(0.0f);
  glm::vec3 base = glm::clamp((1.0f - m) * fromDiffuse + m * fromSpecular, glm::vec3(0.0f), glm::vec3(1.0f));
  return {base, m, glm::clamp(1.0f - glossiness, 0.0f, 1.0f)};
}

struct ImageLoaderContext {
  std::string file;
};

// The files a scene may read: only those inside its own folder, after resolving "..", symbolic links and
// percent-encoding (tinygltf decodes a uri before it asks). tinygltf looks for an external file in the scene's
// folder and then in the working directory ("."); the second is only accepted where it is the same folder.
struct FileAccess {
  std::filesystem::path root;  // the scene's folder, canonical
  std::string baseDir;         // as given to tinygltf, which joins it with each uri
  std::string refused;         // why the first file outside the folder was refused, naming its uri
};

// The uri tinygltf joined with one of its search folders, for messages.
std::string uriOf(const FileAccess& access, const std::string& path) {
  for (const std::string& prefix : {access.baseDir + "/", std::string("./")})
    if (!access.baseDir.empty() || prefix == "./")
      if (path.rfind(prefix, 0) == 0) return path.substr(prefix.size());
  return path;
}

bool insideSceneFolder(FileAccess& access, const std::string& path) {
  std::error_code ec;
  std::filesystem::path resolved = std::filesystem::weakly_canonical(std::filesystem::absolute(path, ec), ec);
  if (ec) return false;
  std::filesystem::path relative = resolved.lexically_relative(access.root);
  bool inside = !relative.empty() && *relative.begin() != ".." && relative != ".";
  // The working-directory candidate ("./uri") is tinygltf's fallback, not what the file names: its refusal is silent.
  bool fallback = path.rfind("./", 0) == 0 && (access.baseDir.empty() || path.rfind(access.baseDir + "/", 0) != 0);
  if (!inside && access.refused.empty() && !fallback)
    access.refused = fmt::format(
        "uri '{}' resolves to {}, outside the scene's folder {} (a scene reads only files "
        "inside its own folder)",
        shortened(uriOf(access, path)), shortened(resolved.string()), access.root.string());
  return inside;
}

bool sceneFileExists(const std::string& path, void* user) {
  auto& access = *static_cast<FileAccess*>(user);
  std::error_code ec;
  return insideSceneFolder(access, path) && std::filesystem::is_regular_file(path, ec);
}

// tinygltf's default expands "~" and "$VARIABLES" (wordexp): a uri is a path, nothing more.
std::string keepFilePath(const std::string& path, void*) { return path; }

bool readSceneFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto& access = *static_cast<FileAccess*>(user);
  if (!insideSceneFolder(access, path)) {
    *err = access.refused;
    return false;
  }
  try {
    std::string bytes = readFile(path);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const Error& error) {
    *err = error.what();
    return false;
  }
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "Lucent does not write glTF files";
  return false;
}

// JSON nesting deeper than this is refused before tinygltf parses it: its JSON-to-Value conversion recurses once per
// level and overflows the stack at some thousands (glTF itself nests about 8 levels; extras may nest more).
constexpr int kMaxJsonDepth = 256;

// The deepest nesting of arrays and objects in `json` and the byte offset where it is first reached.
std::pair<int, size_t> jsonDepth(std::string_view json) {
  int depth = 0, deepest = 0;
  size_t at = 0;
  bool inString = false;
  for (size_t i = 0; i < json.size(); ++i) {
    char c = json[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > deepest) deepest = depth, at = i;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return {deepest, at};
}

// The JSON chunk of a binary glTF (glTF 2.0, 4.4.3), or the whole text of a .gltf; empty if the header is broken
// (tinygltf then says what is wrong).
std::string_view jsonText(bool binary, const std::string& bytes) {
  if (!binary) return bytes;
  if (bytes.size() < 20) return {};
  uint32_t length = 0, type = 0;
  std::memcpy(&length, bytes.data() + 12, 4);
  std::memcpy(&type, bytes.data() + 16, 4);
  if (type != 0x4E4F534Au || length > bytes.size() - 20) return {};
  return std::string_view(bytes).substr(20, length);
}

bool decodeImageForTinygltf(tinygltf::Image* image, const int imageIndex, std::string* err, std::string*, int, int,
                            const unsigned char* bytes, int size, void* user) {
  auto* context = static_cast<ImageLoaderContext*>(user);
  std::string name =
      fmt::format("{}: image {}{}", context->file, imageIndex,
                  image->uri.empty() || image->uri.rfind("data:", 0) == 0 ? "" : " ('" + shortened(image->uri) + "')");
  try {
    Image decoded = decodeImage(bytes, static_cast<size_t>(std::max(size, 0)), name);
    image->width = decoded.width;
    image->height = decoded.height;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image = std::move(decoded.rgba);
    return true;
  } catch (const Error& error) {
    *err += error.what();
    return false;
  }
}

// `line` with each quoted part ('...' or "...") cut to kQuotedLength characters, and the whole to a few of those.
std::string shortenQuoted(const std::string& line) {
  std::string out;
  for (size_t i = 0; i < line.size();) {
    char quote = line[i];
    size_t end = quote == '\'' || quote == '"' ? line.find(quote, i + 1) : std::string::npos;
    if (end == std::string::npos) {
      out += line[i++];
      continue;
    }
    out += quote + shortened(line.substr(i + 1, end - i - 1)) + quote;
    i = end + 1;
  }
  return out.size() > 4 * kQuotedLength ? shortened(out) : out;
}

std::string firstLine(const std::string& text) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) return shortenQuoted(line);
  }
  return "unknown error";
}

// A validated window onto an accessor's elements.
struct AccessorView {
  const uint8_t* data = nullptr;
  size_t stride = 0, count = 0;
  int componentType = 0, components = 0;
  bool normalized = false;

  float component(size_t element, int c) const {
    const uint8_t* p = data + element * stride;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized ? p[c] / 255.0f : p[c];
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        float v = static_cast<int8_t>(p[c]);
        return normalized ? std::max(v / 127.0f, -1.0f) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? v / 65535.0f : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? std::max(v / 32767.0f, -1.0f) : v;
      }
      default:
        return 0.0f;
    }
  }
  uint32_t index(size_t element) const {
    const uint8_t* p = data + element * stride;
    switch (componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return p[0];
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p, 2);
        return v;
      }
      default: {
        uint32_t v;
        std::memcpy(&v, p, 4);
        return v;
      }
    }
  }
};

class Importer {
 public:
  Importer(const tinygltf::Model& model, std::string file, const GltfOptions& options)
      : model_(model), file_(std::move(file)), options_(options) {}

  Scene run() {
    scene_.images.reserve(model_.images.size());
    for (size_t i = 0; i < model_.images.size(); ++i) {
      const tinygltf::Image& in = model_.images[i];
      if (in.image.empty() || in.component != 4 || in.bits != 8)
        error("image {}{} could not be read (missing file or unsupported format)", i,
              in.uri.empty() || in.uri.rfind("data:", 0) == 0 ? "" : " ('" + shortened(in.uri) + "')");
      scene_.images.push_back(Image{in.name.empty() ? in.uri : in.name, in.width, in.height, in.image});
    }
    for (const tinygltf::Sampler& in : model_.samplers) scene_.samplers.push_back(convertSampler(in));
    for (size_t i = 0; i < model_.materials.size(); ++i) scene_.materials.push_back(convertMaterial(i));
    for (size_t i = 0; i < model_.meshes.size(); ++i) scene_.meshes.push_back(convertMesh(i));
    for (size_t i = 0; i < model_.cameras.size(); ++i) scene_.cameras.push_back(convertCamera(i));
    for (size_t i = 0; i < model_.lights.size(); ++i) scene_.lights.push_back(convertLight(i));
    for (size_t i = 0; i < model_.skins.size(); ++i) scene_.skins.push_back(convertSkin(i));
    convertNodes();
    warnAboutWhatIsNotRead();
    if (options_.defaultSun) addDefaultSunIfUnlit();
    return std::move(scene_);
  }

 private:
  template <class... Args>
  [[noreturn]] void error(fmt::format_string<Args...> format, Args&&... args) const {
    fail("{}: {}", file_, fmt::format(format, std::forward<Args>(args)...));
  }

  static Wrap convertWrap(int mode) {
    if (mode == TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE) return Wrap::clampToEdge;
    if (mode == TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT) return Wrap::mirroredRepeat;
    return Wrap::repeat;
  }

  static SamplerDesc convertSampler(const tinygltf::Sampler& in) {
    SamplerDesc out;
    out.magFilter = in.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? Filter::nearest : Filter::linear;
    out.minFilter = (in.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ||
                     in.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST ||
                     in.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR)
                        ? Filter::nearest
                        : Filter::linear;
    out.mipmaps = !(in.minFilter == TINYGLTF_TEXTURE_FILTER_NEAREST || in.minFilter == TINYGLTF_TEXTURE_FILTER_LINEAR);
    out.wrapS = convertWrap(in.wrapS);
    out.wrapT = convertWrap(in.wrapT);
    return out;
  }

  template <class Info>
  TextureRef convertTexture(const Info& info, const std::string& material, const char* slot) const {
    int textureIndex = info.index, texCoord = info.texCoord;
    if (textureIndex < 0) return {};
    if (static_cast<size_t>(textureIndex) >= model_.textures.size())
      error("material '{}' {} refers to texture {}, but the file has {}", material, slot, textureIndex,
            model_.textures.size());
    const tinygltf::Texture& texture = model_.textures[static_cast<size_t>(textureIndex)];
    if (texture.source < 0 || static_cast<size_t>(texture.source) >= model_.images.size())
      error("texture {} refers to image {}, but the file has {}", textureIndex, texture.source, model_.images.size());
    if (texture.sampler >= 0 && static_cast<size_t>(texture.sampler) >= model_.samplers.size())
      error("texture {} refers to sampler {}, but the file has {}", textureIndex, texture.sampler,
            model_.samplers.size());
    TextureRef out{texture.source, texture.sampler};
    if (auto it = info.extensions.find("KHR_texture_transform"); it != info.extensions.end())
      readTextureTransform(it->second, out, texCoord, fmt::format("material '{}' {}", material, slot));
    if (texCoord > 1)
      log(LogLevel::warning,
          "{}: material '{}' {} uses TEXCOORD_{}; Lucent reads TEXCOORD_0 and TEXCOORD_1, so reads it at TEXCOORD_0",
          file_, material, slot, texCoord);
    else
      out.texCoord = texCoord;
    return out;
  }

  // KHR_texture_transform: offset, rotation (radians: the coordinates turn counter-clockwise, the image clockwise) and
  // scale of the texture coordinates, applied as translation * rotation * scale; a texCoord in the extension replaces
  // the texture info's.
  void readTextureTransform(const tinygltf::Value& value, TextureRef& out, int& texCoord,
                            const std::string& where) const {
    if (!value.IsObject()) error("{} KHR_texture_transform is not an object", where);
    auto number = [&](const tinygltf::Value& v, const char* name) {
      if (!v.IsNumber()) error("{} KHR_texture_transform {} is not a number", where, name);
      double d = v.GetNumberAsDouble();
      if (!std::isfinite(d)) error("{} KHR_texture_transform {} is not finite", where, name);
      return static_cast<float>(d);
    };
    auto pair = [&](const char* name, glm::vec2 fallback) {
      if (!value.Has(name)) return fallback;
      const tinygltf::Value& v = value.Get(name);
      if (!v.IsArray() || v.ArrayLen() != 2) error("{} KHR_texture_transform {} is not two numbers", where, name);
      return glm::vec2(number(v.Get(0), name), number(v.Get(1), name));
    };
    glm::vec2 offset = pair("offset", glm::vec2(0.0f)), scale = pair("scale", glm::vec2(1.0f));
    float rotation = value.Has("rotation") ? number(value.Get("rotation"), "rotation") : 0.0f;
    if (value.Has("texCoord")) {
      float set = number(value.Get("texCoord"), "texCoord");
      if (!(set >= 0.0f && set <= 255.0f && set == std::floor(set)))
        error("{} KHR_texture_transform texCoord {} is not a texture coordinate set", where, set);
      texCoord = static_cast<int>(set);
    }
    float c = std::cos(rotation), s = std::sin(rotation);
    // The extension's matrix [[c, s, x], [-s, c, y]] times diag(scale, 1).
    out.uvRow0 = glm::vec3(c * scale.x, s * scale.y, offset.x);
    out.uvRow1 = glm::vec3(-s * scale.x, c * scale.y, offset.y);
  }

  Material convertMaterial(size_t index) {
    const tinygltf::Material& in = model_.materials[index];
    Material out;
    out.name = in.name.empty() ? fmt::format("material{}", index) : in.name;
    const auto& pbr = in.pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() == 4) out.baseColorFactor = glm::vec4(glm::make_vec4(pbr.baseColorFactor.data()));
    if (in.emissiveFactor.size() == 3) out.emissiveFactor = glm::vec3(glm::make_vec3(in.emissiveFactor.data()));
    if (auto it = in.extensions.find("KHR_materials_emissive_strength"); it != in.extensions.end()) {
      const tinygltf::Value& strength = it->second.Get("emissiveStrength");
      if (strength.IsNumber()) out.emissiveStrength = static_cast<float>(strength.GetNumberAsDouble());
      if (!std::isfinite(out.emissiveStrength) || out.emissiveStrength < 0.0f)
        error("material '{}' has an invalid emissiveStrength", out.name);
    }
    out.metallic = static_cast<float>(pbr.metallicFactor);
    out.roughness = static_cast<float>(pbr.roughnessFactor);
    out.normalScale = static_cast<float>(in.normalTexture.scale);
    out.occlusionStrength = static_cast<float>(in.occlusionTexture.strength);
    out.alphaMode = in.alphaMode == "MASK"    ? AlphaMode::mask
                    : in.alphaMode == "BLEND" ? AlphaMode::blend
                                              : AlphaMode::opaque;
    out.alphaCutoff = static_cast<float>(in.alphaCutoff);
    out.doubleSided = in.doubleSided;
    out.baseColor = convertTexture(pbr.baseColorTexture, out.name, "baseColorTexture");
    out.metallicRoughness = convertTexture(pbr.metallicRoughnessTexture, out.name, "metallicRoughnessTexture");
    out.normal = convertTexture(in.normalTexture, out.name, "normalTexture");
    out.occlusion = convertTexture(in.occlusionTexture, out.name, "occlusionTexture");
    out.emissive = convertTexture(in.emissiveTexture, out.name, "emissiveTexture");
    if (auto it = in.extensions.find("KHR_materials_pbrSpecularGlossiness"); it != in.extensions.end())
      convertSpecularGlossiness(it->second, out);
    if (in.extensions.count("KHR_materials_unlit") != 0) makeUnlit(out);
    return out;
  }

  // A textureInfo object read from an extension's JSON (tinygltf parses only the core ones).
  tinygltf::TextureInfo textureInfo(const tinygltf::Value& value, const std::string& where) const {
    tinygltf::TextureInfo info;
    if (!value.IsObject() || !value.Has("index") || !value.Get("index").IsInt())
      error("{} is not a texture reference", where);
    info.index = value.Get("index").GetNumberAsInt();
    if (value.Has("texCoord")) {
      if (!value.Get("texCoord").IsInt()) error("{} texCoord is not an integer", where);
      info.texCoord = value.Get("texCoord").GetNumberAsInt();
    }
    if (value.Has("extensions") && value.Get("extensions").IsObject())
      for (const std::string& key : value.Get("extensions").Keys())
        info.extensions[key] = value.Get("extensions").Get(key);
    return info;
  }

  // KHR_materials_pbrSpecularGlossiness (legacy, still written by some exporters) converted to metallic-roughness
  // (fromSpecularGlossiness): factors alone become factors; with a diffuse or specular-glossiness texture, both are
  // converted texel by texel into a new base colour image (sRGB, the diffuse alpha kept) and metallic-roughness image
  // at the larger one's size (the other read at the nearest texel), read through the diffuse texture's reference
  // (sampler, transform) when there is one.
  void convertSpecularGlossiness(const tinygltf::Value& ext, Material& out) {
    std::string where = fmt::format("material '{}' KHR_materials_pbrSpecularGlossiness", out.name);
    auto numbers = [&](const char* name, int count, std::vector<float> fallback) {
      if (!ext.Has(name)) return fallback;
      const tinygltf::Value& v = ext.Get(name);
      std::vector<float> result;
      if (count == 1) {
        if (!v.IsNumber() || !std::isfinite(v.GetNumberAsDouble())) error("{} {} is not a number", where, name);
        return std::vector<float>{static_cast<float>(v.GetNumberAsDouble())};
      }
      if (!v.IsArray() || static_cast<int>(v.ArrayLen()) != count) error("{} {} is not {} numbers", where, name, count);
      for (int i = 0; i < count; ++i) {
        const tinygltf::Value& e = v.Get(i);
        if (!e.IsNumber() || !std::isfinite(e.GetNumberAsDouble()))
          error("{} {} is not {} numbers", where, name, count);
        result.push_back(static_cast<float>(e.GetNumberAsDouble()));
      }
      return result;
    };
    std::vector<float> df = numbers("diffuseFactor", 4, {1, 1, 1, 1}), sf = numbers("specularFactor", 3, {1, 1, 1});
    glm::vec4 diffuseFactor(df[0], df[1], df[2], df[3]);
    glm::vec3 specularFactor(sf[0], sf[1], sf[2]);
    float glossinessFactor = numbers("glossinessFactor", 1, {1})[0];
    TextureRef diffuseTexture, specularTexture;
    if (ext.Has("diffuseTexture"))
      diffuseTexture =
          convertTexture(textureInfo(ext.Get("diffuseTexture"), where + " diffuseTexture"), out.name, "diffuseTexture");
    if (ext.Has("specularGlossinessTexture"))
      specularTexture =
          convertTexture(textureInfo(ext.Get("specularGlossinessTexture"), where + " specularGlossinessTexture"),
                         out.name, "specularGlossinessTexture");
    out.metallicRoughness = TextureRef{};
    if (!diffuseTexture.valid() && !specularTexture.valid()) {
      MetalRough m = fromSpecularGlossiness(glm::vec3(diffuseFactor), specularFactor, glossinessFactor);
      out.baseColorFactor = glm::vec4(m.baseColor, diffuseFactor.w);
      out.metallic = m.metallic;
      out.roughness = m.roughness;
      out.baseColor = TextureRef{};
      return;
    }
    const Image* diffuseImage =
        diffuseTexture.valid() ? &scene_.images[static_cast<size_t>(diffuseTexture.image)] : nullptr;
    const Image* specularImage =
        specularTexture.valid() ? &scene_.images[static_cast<size_t>(specularTexture.image)] : nullptr;
    auto texels = [](const Image* image) { return image ? static_cast<size_t>(image->width) * image->height : 0u; };
    const Image& size = !specularImage || (diffuseImage && texels(diffuseImage) >= texels(specularImage))
                            ? *diffuseImage
                            : *specularImage;
    int w = size.width, h = size.height;
    const std::array<float, 256>& decode = srgbByteToLinear();
    auto texel = [&](const Image* image, int x, int y) -> const uint8_t* {
      int ix = static_cast<int>(static_cast<int64_t>(x) * image->width / w);
      int iy = static_cast<int>(static_cast<int64_t>(y) * image->height / h);
      return &image->rgba[(static_cast<size_t>(iy) * static_cast<size_t>(image->width) + static_cast<size_t>(ix)) * 4];
    };
    Image base{out.name + " base colour (from specular-glossiness)", w, h,
               std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
    Image metalRough{out.name + " metallic-roughness (from specular-glossiness)", w, h,
                     std::vector<uint8_t>(static_cast<size_t>(w) * h * 4)};
    auto byte = [](float v) { return static_cast<uint8_t>(std::lround(glm::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        glm::vec3 diffuse = glm::vec3(diffuseFactor);
        float alpha = diffuseFactor.w;
        if (diffuseImage) {
          const uint8_t* t = texel(diffuseImage, x, y);
          diffuse *= glm::vec3(decode[t[0]], decode[t[1]], decode[t[2]]);
          alpha *= static_cast<float>(t[3]) / 255.0f;
        }
        glm::vec3 specular = specularFactor;
        float glossiness = glossinessFactor;
        if (specularImage) {
          const uint8_t* t = texel(specularImage, x, y);
          specular *= glm::vec3(decode[t[0]], decode[t[1]], decode[t[2]]);
          glossiness *= static_cast<float>(t[3]) / 255.0f;  // linear (the extension's alpha channel)
        }
        MetalRough m = fromSpecularGlossiness(diffuse, specular, glossiness);
        size_t i = (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)) * 4;
        for (int c = 0; c < 3; ++c) base.rgba[i + static_cast<size_t>(c)] = byte(srgbEncode(m.baseColor[c]));
        base.rgba[i + 3] = byte(alpha);
        metalRough.rgba[i + 0] = 0;
        metalRough.rgba[i + 1] = byte(m.roughness);
        metalRough.rgba[i + 2] = byte(m.metallic);
        metalRough.rgba[i + 3] = 255;
      }
    TextureRef ref = diffuseTexture.valid() ? diffuseTexture : specularTexture;
    if (diffuseTexture.valid() && specularTexture.valid() &&
        (diffuseTexture.sampler != specularTexture.sampler || diffuseTexture.uvRow0 != specularTexture.uvRow0 ||
         diffuseTexture.uvRow1 != specularTexture.uvRow1 || diffuseTexture.texCoord != specularTexture.texCoord))
      log(LogLevel::warning,
          "{}: material '{}' KHR_materials_pbrSpecularGlossiness: its specular-glossiness texture is read through the "
          "diffuse texture's sampler, transform and texture coordinates",
          file_, out.name);
    scene_.images.push_back(std::move(base));
    out.baseColor = ref;
    out.baseColor.image = static_cast<int>(scene_.images.size()) - 1;
    scene_.images.push_back(std::move(metalRough));
    out.metallicRoughness = ref;
    out.metallicRoughness.image = static_cast<int>(scene_.images.size()) - 1;
    out.baseColorFactor = glm::vec4(1.0f);
    out.metallic = out.roughness = 1.0f;
  }

  // KHR_materials_unlit: the surface shows its base colour whatever light falls on it. Lucent makes it an emitter of
  // that colour (the base colour factor and texture become the emission's) that reflects nothing (black, metallic:
  // no diffuse, no specular but Schlick's grazing term), keeping the base colour's alpha for MASK and BLEND. So every
  // pass and the reference tracer show it unlit, and its light reaches the rest of the scene as what it looks like (an
  // unlit sky dome lights the scene). Vertex colours, which multiply the base colour, do not reach the emission.
  static void makeUnlit(Material& m) {
    m.emissiveFactor = glm::vec3(m.baseColorFactor);
    m.emissiveStrength = 1.0f;
    m.emissive = m.baseColor;
    m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, m.baseColorFactor.w);
    m.metallic = 1.0f;
    m.roughness = 1.0f;
    m.metallicRoughness = m.normal = m.occlusion = TextureRef{};
  }

  AccessorView view(int accessorIndex, const std::string& what, int expectedType) const {
    if (accessorIndex < 0 || static_cast<size_t>(accessorIndex) >= model_.accessors.size())
      error("{} refers to accessor {}, but the file has {}", what, accessorIndex, model_.accessors.size());
    const tinygltf::Accessor& accessor = model_.accessors[static_cast<size_t>(accessorIndex)];
    if (accessor.type != expectedType) error("{}: accessor {} has the wrong type", what, accessorIndex);
    return accessor.sparse.isSparse ? sparseView(accessorIndex, what) : plainView(accessorIndex, what);
  }

  // The elements of a plain accessor, in place in its bufferView (checked to lie inside it and its buffer).
  AccessorView plainView(int accessorIndex, const std::string& what) const {
    const tinygltf::Accessor& accessor = model_.accessors[static_cast<size_t>(accessorIndex)];
    if (accessor.bufferView < 0 || static_cast<size_t>(accessor.bufferView) >= model_.bufferViews.size())
      error("{}: accessor {} refers to bufferView {}, but the file has {}", what, accessorIndex, accessor.bufferView,
            model_.bufferViews.size());
    const tinygltf::BufferView& bufferView = model_.bufferViews[static_cast<size_t>(accessor.bufferView)];
    if (bufferView.buffer < 0 || static_cast<size_t>(bufferView.buffer) >= model_.buffers.size())
      error("bufferView {} refers to buffer {}, but the file has {}", accessor.bufferView, bufferView.buffer,
            model_.buffers.size());
    const tinygltf::Buffer& buffer = model_.buffers[static_cast<size_t>(bufferView.buffer)];
    if (bufferView.byteOffset > buffer.data.size() ||
        bufferView.byteLength > buffer.data.size() - bufferView.byteOffset)
      error("bufferView {} (bytes {}..{}) lies outside buffer {} ({} bytes)", accessor.bufferView,
            bufferView.byteOffset, bufferView.byteOffset + bufferView.byteLength, bufferView.buffer,
            buffer.data.size());
    int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
    int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
    int stride = accessor.ByteStride(bufferView);
    if (componentSize <= 0 || components <= 0 || stride <= 0)
      error("{}: accessor {} has an invalid component type or stride", what, accessorIndex);
    size_t elementBytes = static_cast<size_t>(componentSize) * static_cast<size_t>(components);
    if (accessor.count > 0) {
      size_t last = accessor.byteOffset + (accessor.count - 1) * static_cast<size_t>(stride) + elementBytes;
      if (accessor.byteOffset > bufferView.byteLength || last > bufferView.byteLength ||
          (accessor.count - 1) > bufferView.byteLength / static_cast<size_t>(stride))
        error("{}: accessor {} ({} elements) reads past the end of bufferView {} ({} bytes)", what, accessorIndex,
              accessor.count, accessor.bufferView, bufferView.byteLength);
    }
    AccessorView out;
    out.data = buffer.data.data() + bufferView.byteOffset + accessor.byteOffset;
    out.stride = static_cast<size_t>(stride);
    out.count = accessor.count;
    out.componentType = accessor.componentType;
    out.components = components;
    out.normalized = accessor.normalized;
    return out;
  }

  // Bytes [offset, offset + length) of bufferView `index`, checked to lie inside it and its buffer.
  const uint8_t* bufferViewBytes(int index, size_t offset, size_t length, const std::string& what) const {
    if (index < 0 || static_cast<size_t>(index) >= model_.bufferViews.size())
      error("{} refer to bufferView {}, but the file has {}", what, index, model_.bufferViews.size());
    const tinygltf::BufferView& bufferView = model_.bufferViews[static_cast<size_t>(index)];
    if (bufferView.buffer < 0 || static_cast<size_t>(bufferView.buffer) >= model_.buffers.size())
      error("bufferView {} refers to buffer {}, but the file has {}", index, bufferView.buffer, model_.buffers.size());
    const tinygltf::Buffer& buffer = model_.buffers[static_cast<size_t>(bufferView.buffer)];
    if (bufferView.byteOffset > buffer.data.size() ||
        bufferView.byteLength > buffer.data.size() - bufferView.byteOffset)
      error("bufferView {} (bytes {}..{}) lies outside buffer {} ({} bytes)", index, bufferView.byteOffset,
            bufferView.byteOffset + bufferView.byteLength, bufferView.buffer, buffer.data.size());
    if (offset > bufferView.byteLength || length > bufferView.byteLength - offset)
      error("{} (bytes {}..{}) read past the end of bufferView {} ({} bytes)", what, offset, offset + length, index,
            bufferView.byteLength);
    return buffer.data.data() + bufferView.byteOffset + offset;
  }

  // A sparse accessor (glTF 2.0, 3.6.2.3): its bufferView's elements (zeros without one) with `sparse.count` of them
  // replaced, copied once into a tightly packed array the importer keeps. Without a bufferView nothing in the file
  // bounds the count, so a sparse accessor holds at most kMaxSparseElements.
  static constexpr size_t kMaxSparseElements = size_t{1} << 24;
  AccessorView sparseView(int accessorIndex, const std::string& what) const {
    const tinygltf::Accessor& accessor = model_.accessors[static_cast<size_t>(accessorIndex)];
    int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
    int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type));
    if (componentSize <= 0 || components <= 0)
      error("{}: accessor {} has an invalid component type", what, accessorIndex);
    if (accessor.count > kMaxSparseElements)
      error("{}: sparse accessor {} has {} elements; Lucent reads at most {}", what, accessorIndex, accessor.count,
            kMaxSparseElements);
    const auto& sparse = accessor.sparse;
    if (sparse.count <= 0 || static_cast<size_t>(sparse.count) > accessor.count)
      error("{}: sparse accessor {} replaces {} of its {} elements", what, accessorIndex, sparse.count, accessor.count);
    int indexBytes = sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 1
                     : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 2
                     : sparse.indices.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT   ? 4
                                                                                              : 0;
    if (indexBytes == 0 || sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
      error("{}: sparse accessor {} has an invalid index type or offset", what, accessorIndex);
    size_t elementBytes = static_cast<size_t>(componentSize) * static_cast<size_t>(components);
    size_t count = static_cast<size_t>(sparse.count);
    const uint8_t* indices = bufferViewBytes(sparse.indices.bufferView, static_cast<size_t>(sparse.indices.byteOffset),
                                             count * static_cast<size_t>(indexBytes),
                                             fmt::format("{}: sparse accessor {} indices", what, accessorIndex));
    const uint8_t* values =
        bufferViewBytes(sparse.values.bufferView, static_cast<size_t>(sparse.values.byteOffset), count * elementBytes,
                        fmt::format("{}: sparse accessor {} values", what, accessorIndex));
    std::vector<uint8_t>& dense = dense_.emplace_back(accessor.count * elementBytes, uint8_t{0});
    if (accessor.bufferView >= 0) {
      AccessorView base = plainView(accessorIndex, what);
      for (size_t i = 0; i < accessor.count; ++i)
        std::memcpy(dense.data() + i * elementBytes, base.data + i * base.stride, elementBytes);
    }
    for (size_t k = 0; k < count; ++k) {
      uint32_t index = 0;  // glTF is little-endian, as is every machine Lucent runs on
      std::memcpy(&index, indices + k * static_cast<size_t>(indexBytes), static_cast<size_t>(indexBytes));
      if (index >= accessor.count)
        error("{}: sparse accessor {} replaces element {}, but it has {}", what, accessorIndex, index, accessor.count);
      std::memcpy(dense.data() + static_cast<size_t>(index) * elementBytes, values + k * elementBytes, elementBytes);
    }
    AccessorView out;
    out.data = dense.data();
    out.stride = elementBytes;
    out.count = accessor.count;
    out.componentType = accessor.componentType;
    out.components = components;
    out.normalized = accessor.normalized;
    return out;
  }

  bool quantized() const {
    return std::find(model_.extensionsUsed.begin(), model_.extensionsUsed.end(), "KHR_mesh_quantization") !=
           model_.extensionsUsed.end();
  }

  void appendPrimitive(Mesh& mesh, const tinygltf::Primitive& in, const std::string& where) {
    int mode = in.mode < 0 ? TINYGLTF_MODE_TRIANGLES : in.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      log(LogLevel::warning, "{}: {} draws points or lines; skipped", file_, where);
      return;
    }
    auto position = in.attributes.find("POSITION");
    if (position == in.attributes.end()) error("{} has no POSITION attribute", where);
    AccessorView positions = view(position->second, where + " POSITION", TINYGLTF_TYPE_VEC3);
    // KHR_mesh_quantization lets positions be 8- or 16-bit integers (normalized or not; the node's transform scales
    // them); the core specification wants floats.
    if (positions.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT &&
        (!quantized() || positions.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT))
      error("{} POSITION is not float (8- and 16-bit integer positions need KHR_mesh_quantization)", where);
    size_t vertexCount = positions.count;
    if (vertexCount == 0) return;
    if (vertexCount > (1u << 31)) error("{} has too many vertices", where);

    Primitive out;
    out.firstVertex = static_cast<uint32_t>(scene_.vertices.size());
    out.vertexCount = static_cast<uint32_t>(vertexCount);
    std::vector<Vertex> vertices(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) {
      glm::vec3 p(positions.component(i, 0), positions.component(i, 1), positions.component(i, 2));
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        error("{} POSITION {} is not finite ({}, {}, {})", where, i, p.x, p.y, p.z);
      vertices[i].position = p;
      vertices[i].tangent = glm::vec4(0.0f);
      out.bounds.extend(p);
    }
    auto readAttribute = [&](const char* name, int type, int count, auto store) {
      auto it = in.attributes.find(name);
      if (it == in.attributes.end()) return false;
      AccessorView attribute = view(it->second, where + " " + name, type);
      if (attribute.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        error("{} {} has 32-bit integer components, which no glTF attribute may have", where, name);
      if (attribute.count != vertexCount)
        error("{} {} has {} elements but POSITION has {}", where, name, attribute.count, vertexCount);
      for (size_t i = 0; i < vertexCount; ++i) {
        float v[4] = {0, 0, 0, 0};
        for (int c = 0; c < count; ++c) {
          v[c] = attribute.component(i, c);
          if (!std::isfinite(v[c])) error("{} {} {} is not finite", where, name, i);
        }
        store(vertices[i], v);
      }
      return true;
    };
    std::vector<size_t> zeroNormals;
    bool hasNormals = readAttribute("NORMAL", TINYGLTF_TYPE_VEC3, 3, [&](Vertex& vertex, const float* v) {
      glm::vec3 n(v[0], v[1], v[2]);
      float length = glm::length(n);
      if (!(length > 0.0f)) zeroNormals.push_back(static_cast<size_t>(&vertex - vertices.data()));
      vertex.normal = length > 0.0f ? n / length : glm::vec3(0, 0, 1);
    });
    bool hasTangents = readAttribute("TANGENT", TINYGLTF_TYPE_VEC4, 4, [](Vertex& vertex, const float* v) {
      vertex.tangent = glm::vec4(v[0], v[1], v[2], v[3] < 0.0f ? -1.0f : 1.0f);
    });
    bool hasTexcoords = readAttribute("TEXCOORD_0", TINYGLTF_TYPE_VEC2, 2,
                                      [](Vertex& vertex, const float* v) { vertex.texcoord = glm::vec2(v[0], v[1]); });
    // TEXCOORD_1 only where a material of the file reads it (then for every vertex, as the colours below).
    std::vector<glm::vec2> texcoords1;
    bool hasTexcoords1 = false;
    if (readsTexcoords1()) {
      texcoords1.assign(vertexCount, glm::vec2(0.0f));
      hasTexcoords1 = readAttribute("TEXCOORD_1", TINYGLTF_TYPE_VEC2, 2, [&](Vertex& vertex, const float* v) {
        texcoords1[static_cast<size_t>(&vertex - vertices.data())] = glm::vec2(v[0], v[1]);
      });
    }
    std::vector<uint32_t> colors;
    if (auto color = in.attributes.find("COLOR_0"); color != in.attributes.end()) {
      bool known = color->second >= 0 && static_cast<size_t>(color->second) < model_.accessors.size();
      int type = known ? model_.accessors[static_cast<size_t>(color->second)].type : TINYGLTF_TYPE_VEC4;
      if (type != TINYGLTF_TYPE_VEC3 && type != TINYGLTF_TYPE_VEC4) error("{} COLOR_0 must be VEC3 or VEC4", where);
      colors.assign(vertexCount, kOpaqueWhite);
      // Colours lie in [0, 1] (float, or normalized 8- and 16-bit integers): other values are clamped to it.
      readAttribute("COLOR_0", type, type == TINYGLTF_TYPE_VEC3 ? 3 : 4, [&](Vertex& vertex, const float* v) {
        uint32_t packed = 0;
        for (int c = 0; c < 4; ++c) {
          float value = c == 3 && type == TINYGLTF_TYPE_VEC3 ? 1.0f : std::clamp(v[c], 0.0f, 1.0f);
          packed |= static_cast<uint32_t>(std::lround(value * 255.0f)) << (8 * c);
        }
        colors[static_cast<size_t>(&vertex - vertices.data())] = packed;
      });
    }

    // Skinning (JOINTS_0, WEIGHTS_0: four influences; weights scaled to sum to 1) and morph targets (POSITION and
    // NORMAL displacements; TANGENT ones are not read: tangents follow the skin only).
    std::vector<SkinVertex> skinning;
    bool hasJoints = in.attributes.count("JOINTS_0") != 0, hasWeights = in.attributes.count("WEIGHTS_0") != 0;
    if (hasJoints != hasWeights)
      error("{} has {} without {}", where, hasJoints ? "JOINTS_0" : "WEIGHTS_0", hasJoints ? "WEIGHTS_0" : "JOINTS_0");
    if (hasJoints) {
      skinning.resize(vertexCount);
      readAttribute("JOINTS_0", TINYGLTF_TYPE_VEC4, 4, [&](Vertex& vertex, const float* v) {
        SkinVertex& s = skinning[static_cast<size_t>(&vertex - vertices.data())];
        for (int c = 0; c < 4; ++c) {
          if (!(v[c] >= 0.0f)) error("{} JOINTS_0 has a negative joint", where);
          s.joints[c] = static_cast<uint32_t>(v[c]);
        }
      });
      readAttribute("WEIGHTS_0", TINYGLTF_TYPE_VEC4, 4, [&](Vertex& vertex, const float* v) {
        SkinVertex& s = skinning[static_cast<size_t>(&vertex - vertices.data())];
        glm::vec4 w(std::max(v[0], 0.0f), std::max(v[1], 0.0f), std::max(v[2], 0.0f), std::max(v[3], 0.0f));
        float sum = w.x + w.y + w.z + w.w;
        s.weights = sum > 0.0f ? w / sum : glm::vec4(0.0f);
      });
    }
    std::vector<MorphDelta> deltas;
    if (in.targets.size() > kMaxMorphTargets)
      error("{} has {} morph targets; Lucent reads at most {}", where, in.targets.size(), kMaxMorphTargets);
    if (scene_.morphDeltas.size() + in.targets.size() * vertexCount > kMaxMorphDeltas)
      error("{} has {} morph targets of {} vertices; Lucent reads at most {} displacements in a file", where,
            in.targets.size(), vertexCount, kMaxMorphDeltas);
    for (size_t t = 0; t < in.targets.size(); ++t) {
      size_t first = deltas.size();
      deltas.resize(first + vertexCount);
      for (const char* name : {"POSITION", "NORMAL"}) {
        auto it = in.targets[t].find(name);
        if (it == in.targets[t].end()) continue;
        std::string what = fmt::format("{} morph target {} {}", where, t, name);
        AccessorView delta = view(it->second, what, TINYGLTF_TYPE_VEC3);
        if (delta.count != vertexCount) error("{} has {} elements but POSITION has {}", what, delta.count, vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) {
          glm::vec3 d(delta.component(i, 0), delta.component(i, 1), delta.component(i, 2));
          if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) error("{} {} is not finite", what, i);
          (name[0] == 'P' ? deltas[first + i].position : deltas[first + i].normal) = d;
        }
      }
    }

    std::vector<uint32_t> indices;
    if (in.indices >= 0) {
      AccessorView indexView = view(in.indices, where + " indices", TINYGLTF_TYPE_SCALAR);
      if (indexView.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          indexView.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          indexView.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        error("{} indices must be unsigned byte, short or int", where);
      indices.resize(indexView.count);
      for (size_t i = 0; i < indexView.count; ++i) {
        indices[i] = indexView.index(i);
        if (indices[i] >= vertexCount)
          error("{} index {} is {}, but the primitive has {} vertices", where, i, indices[i], vertexCount);
      }
    } else {
      indices.resize(vertexCount);
      for (size_t i = 0; i < vertexCount; ++i) indices[i] = static_cast<uint32_t>(i);
    }
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP || mode == TINYGLTF_MODE_TRIANGLE_FAN) {
      std::vector<uint32_t> list;
      for (size_t i = 2; i < indices.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_FAN)
          list.insert(list.end(), {indices[0], indices[i - 1], indices[i]});
        else if (i % 2 == 0)
          list.insert(list.end(), {indices[i - 2], indices[i - 1], indices[i]});
        else
          list.insert(list.end(), {indices[i - 1], indices[i - 2], indices[i]});
      }
      indices = std::move(list);
    }
    if (indices.size() % 3 != 0) error("{} has {} indices, not a multiple of 3", where, indices.size());
    if (indices.empty()) return;
    if (!hasNormals) generateNormals(vertices, indices);
    if (!zeroNormals.empty()) {
      // A zero normal has no direction: such vertices take the area-weighted normal of their faces.
      std::vector<Vertex> faces = vertices;
      generateNormals(faces, indices);
      for (size_t i : zeroNormals) vertices[i].normal = faces[i].normal;
      log(LogLevel::warning, "{}: {} NORMAL has {} zero vector(s) of {}; using the faces' normals there", file_, where,
          zeroNormals.size(), vertexCount);
    }
    if (!hasTangents) generateTangents(vertices, indices);

    if (in.material >= 0 && static_cast<size_t>(in.material) >= model_.materials.size())
      error("{} refers to material {}, but the file has {}", where, in.material, model_.materials.size());
    out.material = in.material >= 0 ? in.material : defaultMaterial();
    if (in.material >= 0) {
      const Material& m = scene_.materials[static_cast<size_t>(in.material)];
      for (int set = 0; set < 2; ++set) {
        bool reads = false;
        for (const TextureRef* t : {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion, &m.emissive})
          reads = reads || (t->valid() && t->texCoord == set);
        if (reads && !(set == 0 ? hasTexcoords : hasTexcoords1))
          log(LogLevel::warning,
              "{}: {} has no TEXCOORD_{}, but its material '{}' reads textures there: they are read at (0, 0)", file_,
              where, set, m.name);
      }
    }
    out.firstIndex = static_cast<uint32_t>(scene_.indices.size());
    out.indexCount = static_cast<uint32_t>(indices.size());
    if (!skinning.empty() || !scene_.skinning.empty()) {  // as the colours below: zero weights where not skinned
      scene_.skinning.resize(scene_.vertices.size());
      if (skinning.empty()) skinning.resize(vertexCount);
      scene_.skinning.insert(scene_.skinning.end(), skinning.begin(), skinning.end());
    }
    out.firstDelta = static_cast<uint32_t>(scene_.morphDeltas.size());
    out.targetCount = static_cast<uint32_t>(in.targets.size());
    scene_.morphDeltas.insert(scene_.morphDeltas.end(), deltas.begin(), deltas.end());
    // Vertex colours for every vertex once any primitive has them (white for the others), none otherwise.
    if (!colors.empty() || !scene_.colors.empty()) {
      scene_.colors.resize(scene_.vertices.size(), kOpaqueWhite);  // the vertices before the first coloured one
      if (colors.empty()) colors.assign(vertexCount, kOpaqueWhite);
      scene_.colors.insert(scene_.colors.end(), colors.begin(), colors.end());
    }
    scene_.texcoords1.insert(scene_.texcoords1.end(), texcoords1.begin(), texcoords1.end());
    scene_.vertices.insert(scene_.vertices.end(), vertices.begin(), vertices.end());
    scene_.indices.insert(scene_.indices.end(), indices.begin(), indices.end());
    mesh.primitives.push_back(out);
  }

  // Whether a material of the file reads TEXCOORD_1 (materials are converted before meshes).
  bool readsTexcoords1() {
    if (readsTexcoords1_ < 0) {
      readsTexcoords1_ = 0;
      for (const Material& m : scene_.materials)
        for (const TextureRef* t : {&m.baseColor, &m.metallicRoughness, &m.normal, &m.occlusion, &m.emissive})
          if (t->valid() && t->texCoord == 1) readsTexcoords1_ = 1;
    }
    return readsTexcoords1_ == 1;
  }

  int defaultMaterial() {
    if (defaultMaterial_ < 0) {
      defaultMaterial_ = static_cast<int>(model_.materials.size() + 0);
      // Appended after every file material: scene_.materials is filled before meshes are converted.
      Material material;
      material.name = "glTF default material";
      scene_.materials.push_back(material);
    }
    return defaultMaterial_;
  }

  Mesh convertMesh(size_t index) {
    const tinygltf::Mesh& in = model_.meshes[index];
    Mesh out;
    out.name = in.name.empty() ? fmt::format("mesh{}", index) : in.name;
    for (size_t p = 0; p < in.primitives.size(); ++p)
      appendPrimitive(out, in.primitives[p], fmt::format("mesh '{}' primitive {}", out.name, p));
    uint32_t targets = 0;
    for (const Primitive& primitive : out.primitives) targets = std::max(targets, primitive.targetCount);
    out.weights.assign(targets, 0.0f);
    for (size_t i = 0; i < in.weights.size() && i < targets; ++i) {
      out.weights[i] = static_cast<float>(in.weights[i]);
      if (!std::isfinite(out.weights[i])) error("mesh '{}' weight {} is not finite", out.name, i);
    }
    return out;
  }

  Skin convertSkin(size_t index) const {
    const tinygltf::Skin& in = model_.skins[index];
    Skin out;
    out.name = in.name.empty() ? fmt::format("skin{}", index) : in.name;
    if (in.joints.empty()) error("skin '{}' has no joints", out.name);
    for (int joint : in.joints) {
      if (joint < 0 || static_cast<size_t>(joint) >= model_.nodes.size())
        error("skin '{}' names joint node {}, but the file has {}", out.name, joint, model_.nodes.size());
      out.joints.push_back(joint);
    }
    out.inverseBind.assign(out.joints.size(), glm::mat4(1.0f));
    if (in.inverseBindMatrices >= 0) {
      std::string what = fmt::format("skin '{}' inverseBindMatrices", out.name);
      AccessorView matrices = view(in.inverseBindMatrices, what, TINYGLTF_TYPE_MAT4);
      if (matrices.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) error("{} are not floats", what);
      if (matrices.count < out.joints.size())
        error("{} has {} matrices for {} joints", what, matrices.count, out.joints.size());
      for (size_t j = 0; j < out.joints.size(); ++j)
        for (int c = 0; c < 16; ++c) {
          float v = matrices.component(j, c);
          if (!std::isfinite(v)) error("{} {} is not finite", what, j);
          out.inverseBind[j][c / 4][c % 4] = v;
        }
    }
    return out;
  }

  Camera convertCamera(size_t index) const {
    const tinygltf::Camera& in = model_.cameras[index];
    Camera out;
    out.name = in.name.empty() ? fmt::format("camera{}", index) : in.name;
    if (in.type == "orthographic") {
      out.perspective = false;
      out.xmag = static_cast<float>(in.orthographic.xmag);
      out.ymag = static_cast<float>(in.orthographic.ymag);
      out.znear = static_cast<float>(in.orthographic.znear);
      out.zfar = static_cast<float>(in.orthographic.zfar);
      if (!(out.zfar > out.znear) || !(out.znear >= 0.0f))
        error("camera '{}' has an invalid orthographic depth range [{}, {}]", out.name, out.znear, out.zfar);
      if (!(std::abs(out.xmag) >= kMinMagnification) || !(std::abs(out.ymag) >= kMinMagnification) ||
          !std::isfinite(out.xmag) || !std::isfinite(out.ymag))
        error("camera '{}' has an orthographic magnification of {} x {}: each must be a finite {} or more", out.name,
              out.xmag, out.ymag, kMinMagnification);
      if (out.xmag < 0.0f || out.ymag < 0.0f) {
        // glTF 2.0 (5.13): xmag and ymag SHOULD NOT be negative; read as the magnitude they give.
        log(LogLevel::warning, "{}: camera '{}' has a negative orthographic magnification ({} x {}); using {} x {}",
            file_, out.name, out.xmag, out.ymag, std::abs(out.xmag), std::abs(out.ymag));
        out.xmag = std::abs(out.xmag), out.ymag = std::abs(out.ymag);
      }
    } else {
      out.yfov = static_cast<float>(in.perspective.yfov);
      out.aspectRatio = static_cast<float>(in.perspective.aspectRatio);
      out.znear = static_cast<float>(in.perspective.znear);
      out.zfar = static_cast<float>(in.perspective.zfar);
      if (!(out.yfov >= kMinFieldOfView && out.yfov < 3.14159f))
        error("camera '{}' has a vertical field of view of {} rad, outside [{}, pi)", out.name, out.yfov,
              kMinFieldOfView);
      if (!(out.znear > 0.0f) || (out.zfar != 0.0f && !(out.zfar > out.znear)))
        error("camera '{}' has an invalid perspective depth range [{}, {}]", out.name, out.znear, out.zfar);
    }
    return out;
  }

  Light convertLight(size_t index) const {
    const tinygltf::Light& in = model_.lights[index];
    Light out;
    out.name = in.name.empty() ? fmt::format("light{}", index) : in.name;
    if (in.type == "directional")
      out.type = LightType::directional;
    else if (in.type == "point")
      out.type = LightType::point;
    else if (in.type == "spot")
      out.type = LightType::spot;
    else
      error("light '{}' has unknown type '{}'", out.name, in.type);
    if (in.color.size() == 3) out.color = glm::vec3(glm::make_vec3(in.color.data()));
    if (!(out.color.x >= 0.0f && out.color.y >= 0.0f && out.color.z >= 0.0f) ||
        !std::isfinite(out.color.x + out.color.y + out.color.z))
      error("light '{}' has colour ({}, {}, {}): each component must be finite and >= 0", out.name, out.color.x,
            out.color.y, out.color.z);
    out.intensity = static_cast<float>(in.intensity);
    out.range = static_cast<float>(in.range);
    out.innerConeAngle = static_cast<float>(in.spot.innerConeAngle);
    out.outerConeAngle = static_cast<float>(in.spot.outerConeAngle);
    if (!std::isfinite(out.intensity) || out.intensity < 0.0f || !(out.range >= 0.0f))
      error("light '{}' has an invalid intensity or range", out.name);
    if (out.type == LightType::spot &&
        !(out.innerConeAngle >= 0.0f && out.innerConeAngle < out.outerConeAngle && out.outerConeAngle <= 1.5707964f))
      error("light '{}' has invalid cone angles (need 0 <= inner < outer <= pi/2)", out.name);
    return out;
  }

  // EXT_mesh_gpu_instancing: a node's mesh drawn once per instance, at the instance's translation, rotation and scale
  // within the node. Each instance becomes a child node holding the mesh (the node keeps none), so everything that
  // walks nodes (bounds, draws, voxelization, the reference tracer) sees every instance.
  static constexpr size_t kMaxInstances = 65536;
  void expandInstances(size_t index) {
    const tinygltf::Node& in = model_.nodes[index];
    auto it = in.extensions.find("EXT_mesh_gpu_instancing");
    if (it == in.extensions.end() || in.mesh < 0) return;
    const std::string where = fmt::format("node '{}' EXT_mesh_gpu_instancing", scene_.nodes[index].name);
    const tinygltf::Value& attributes = it->second.Get("attributes");
    if (!attributes.IsObject()) error("{} has no attributes", where);
    std::optional<AccessorView> translation, rotation, scale;
    size_t instances = 0;
    bool first = true;
    auto read = [&](const char* name, int type, std::optional<AccessorView>& out) {
      const tinygltf::Value& accessor = attributes.Get(name);
      if (!accessor.IsNumber()) return;
      out = view(accessor.GetNumberAsInt(), where + " " + name, type);
      if (!first && out->count != instances)
        error("{} {} has {} elements, the other attributes {}", where, name, out->count, instances);
      instances = out->count;
      first = false;
    };
    read("TRANSLATION", TINYGLTF_TYPE_VEC3, translation);
    read("ROTATION", TINYGLTF_TYPE_VEC4, rotation);
    read("SCALE", TINYGLTF_TYPE_VEC3, scale);
    if (first) error("{} has none of TRANSLATION, ROTATION and SCALE", where);
    if (instances > kMaxInstances)
      error("{} has {} instances; Lucent reads at most {}", where, instances, kMaxInstances);
    int mesh = scene_.nodes[index].mesh;
    scene_.nodes[index].mesh = -1;
    for (size_t k = 0; k < instances; ++k) {
      auto vec3 = [&](const std::optional<AccessorView>& a, glm::vec3 fallback) {
        return a ? glm::vec3(a->component(k, 0), a->component(k, 1), a->component(k, 2)) : fallback;
      };
      glm::mat4 t = glm::translate(glm::mat4(1.0f), vec3(translation, glm::vec3(0.0f)));
      glm::mat4 r(1.0f);
      if (rotation) {
        glm::quat q(rotation->component(k, 3), rotation->component(k, 0), rotation->component(k, 1),
                    rotation->component(k, 2));
        if (!(glm::length(q) > 0.0f)) error("{} ROTATION {} is not a rotation", where, k);
        r = glm::mat4_cast(glm::normalize(q));
      }
      glm::mat4 local = t * r * glm::scale(glm::mat4(1.0f), vec3(scale, glm::vec3(1.0f)));
      for (float v : std::span<const float>(glm::value_ptr(local), 16))
        if (!std::isfinite(v)) error("{} instance {} has a non-finite transform", where, k);
      Node instance;
      instance.name = fmt::format("{} instance {}", scene_.nodes[index].name, k);
      instance.parent = static_cast<int>(index);
      instance.local = local;
      instance.mesh = mesh;
      instance.dynamic = scene_.nodes[index].dynamic;
      scene_.nodes.push_back(instance);
      scene_.nodes[index].children.push_back(static_cast<int>(scene_.nodes.size()) - 1);
    }
  }

  static glm::mat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) {
      glm::dmat4 m = glm::make_mat4(node.matrix.data());
      return glm::mat4(m);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (node.translation.size() == 3)
      t = glm::translate(glm::mat4(1.0f), glm::vec3(glm::make_vec3(node.translation.data())));
    if (node.rotation.size() == 4) {
      glm::quat q(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                  static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]));
      r = glm::mat4_cast(glm::normalize(q));
    }
    if (node.scale.size() == 3) s = glm::scale(glm::mat4(1.0f), glm::vec3(glm::make_vec3(node.scale.data())));
    return t * r * s;
  }

  void convertNodes() {
    const size_t count = model_.nodes.size();
    scene_.nodes.resize(count);
    for (size_t i = 0; i < count; ++i) {
      const tinygltf::Node& in = model_.nodes[i];
      Node& out = scene_.nodes[i];
      out.name = in.name.empty() ? fmt::format("node{}", i) : in.name;
      out.local = localTransform(in);
      if (in.matrix.size() != 16) {
        if (in.translation.size() == 3) out.translation = glm::vec3(glm::make_vec3(in.translation.data()));
        if (in.rotation.size() == 4) out.rotation = glm::normalize(glm::vec4(glm::make_vec4(in.rotation.data())));
        if (in.scale.size() == 3) out.scale = glm::vec3(glm::make_vec3(in.scale.data()));
      }
      for (float v : std::span<const float>(glm::value_ptr(out.local), 16))
        if (!std::isfinite(v)) error("node '{}' has a non-finite transform", out.name);
      if (in.mesh >= 0 && static_cast<size_t>(in.mesh) >= model_.meshes.size())
        error("node '{}' refers to mesh {}, but the file has {}", out.name, in.mesh, model_.meshes.size());
      if (in.camera >= 0 && static_cast<size_t>(in.camera) >= model_.cameras.size())
        error("node '{}' refers to camera {}, but the file has {}", out.name, in.camera, model_.cameras.size());
      out.mesh = in.mesh;
      out.camera = in.camera;
      if (in.skin >= 0) {
        if (static_cast<size_t>(in.skin) >= scene_.skins.size())
          error("node '{}' refers to skin {}, but the file has {}", out.name, in.skin, scene_.skins.size());
        if (in.mesh < 0) error("node '{}' has a skin but no mesh", out.name);
        out.skin = in.skin;
      }
      for (double w : in.weights) {
        out.weights.push_back(static_cast<float>(w));
        if (!std::isfinite(out.weights.back())) error("node '{}' has a weight that is not finite", out.name);
      }
      if (in.extras.IsObject() && in.extras.Has("dynamic") && in.extras.Get("dynamic").IsBool())
        out.dynamic = in.extras.Get("dynamic").Get<bool>();
      if (auto it = in.extensions.find("KHR_lights_punctual"); it != in.extensions.end()) {
        const tinygltf::Value& light = it->second.Get("light");
        int lightIndex = light.IsNumber() ? light.GetNumberAsInt() : -1;
        if (lightIndex < 0 || static_cast<size_t>(lightIndex) >= model_.lights.size())
          error("node '{}' refers to light {}, but the file has {}", out.name, lightIndex, model_.lights.size());
        out.light = lightIndex;
      }
      for (int child : in.children) {
        if (child < 0 || static_cast<size_t>(child) >= count)
          error("node '{}' has child {}, but the file has {} nodes", out.name, child, count);
        if (scene_.nodes[static_cast<size_t>(child)].parent >= 0 &&
            scene_.nodes[static_cast<size_t>(child)].parent != static_cast<int>(i))
          error("node {} has two parents", child);
        scene_.nodes[static_cast<size_t>(child)].parent = static_cast<int>(i);
        out.children.push_back(child);
      }
    }
    // Nodes that animations move are dynamic (the flag drives re-voxelization).
    convertAnimations();
    for (const Animation& animation : scene_.animations)
      for (const AnimationChannel& channel : animation.channels)
        scene_.nodes[static_cast<size_t>(channel.node)].dynamic = true;
    for (size_t i = 0; i < count; ++i) expandInstances(i);  // after the flags: instances move with their node
    // The displayed scene: `scene`, else scene 0, else every parentless node.
    if (!model_.scenes.empty()) {
      int sceneIndex = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (static_cast<size_t>(sceneIndex) >= model_.scenes.size())
        error("scene {} is the default, but the file has {} scenes", sceneIndex, model_.scenes.size());
      for (int root : model_.scenes[static_cast<size_t>(sceneIndex)].nodes) {
        if (root < 0 || static_cast<size_t>(root) >= count)
          error("scene {} lists node {}, but the file has {} nodes", sceneIndex, root, count);
        scene_.roots.push_back(root);
      }
    } else {
      for (size_t i = 0; i < count; ++i)
        if (scene_.nodes[i].parent < 0) scene_.roots.push_back(static_cast<int>(i));
      if (count > 0)
        log(LogLevel::warning, "{}: the file has no scene; showing its {} node(s) without a parent", file_,
            scene_.roots.size());
    }
    if (scene_.roots.empty()) log(LogLevel::warning, "{}: the scene has no nodes: nothing to draw", file_);
    // Depth first, in the file's order, without recursion: a chain of nodes may be as long as the file.
    std::vector<bool> visited(scene_.nodes.size(), false);  // the file's nodes and the instances added to them
    std::vector<std::pair<int, glm::mat4>> pending;
    for (auto root = scene_.roots.rbegin(); root != scene_.roots.rend(); ++root)
      pending.push_back({*root, glm::mat4(1.0f)});
    while (!pending.empty()) {
      auto [index, parentWorld] = pending.back();
      pending.pop_back();
      Node& node = scene_.nodes[static_cast<size_t>(index)];
      if (visited[static_cast<size_t>(index)]) error("node '{}' is part of a cycle", node.name);
      visited[static_cast<size_t>(index)] = true;
      node.world = parentWorld * node.local;
      if (node.mesh >= 0) {
        scene_.meshNodes.push_back(index);
        for (const Primitive& primitive : scene_.meshes[static_cast<size_t>(node.mesh)].primitives)
          scene_.bounds.extend(transformBounds(primitive.bounds, node.world));
      }
      if (node.camera >= 0) {
        // The camera's axes are the world matrix's columns with their scale removed: a zero scale leaves none.
        glm::mat3 axes(node.world);
        bool degenerate = false;
        for (int c = 0; c < 3; ++c) {
          float length = glm::length(axes[c]);
          degenerate = degenerate || !(length > 0.0f) || !std::isfinite(length);
          if (!degenerate) axes[c] /= length;
        }
        if (degenerate || !(std::abs(glm::determinant(axes)) > 1e-6f))
          error("camera node '{}' has a degenerate transform (a zero scale): it has no view direction", node.name);
        scene_.cameraNodes.push_back(index);
      }
      if (node.light >= 0) scene_.lightNodes.push_back(index);
      for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
        if (node.dynamic) scene_.nodes[static_cast<size_t>(*child)].dynamic = true;  // it moves with its parent
        pending.push_back({*child, node.world});
      }
    }
    prepareDeformation();
    extendBoundsOverAnimations();
  }

  // Meshes that deform: each deformed node gets a mesh of its own (a copy of its vertices when another node draws
  // the same mesh), the file's vertices are kept as restVertices, and the scene is posed as it stands (skins by their
  // joints' rest transforms); the bounds are taken again over the posed vertices.
  void prepareDeformation() {
    std::vector<int> uses(scene_.meshes.size(), 0);
    for (int index : scene_.meshNodes) ++uses[static_cast<size_t>(scene_.nodes[static_cast<size_t>(index)].mesh)];
    for (int index : scene_.meshNodes) {
      Node& node = scene_.nodes[static_cast<size_t>(index)];
      bool morphs = !scene_.meshes[static_cast<size_t>(node.mesh)].weights.empty();
      if (node.skin < 0 && !morphs) continue;
      if (node.skin >= 0) {
        if (scene_.skinning.empty()) error("node '{}' has a skin, but its mesh has no JOINTS_0", node.name);
        size_t joints = scene_.skins[static_cast<size_t>(node.skin)].joints.size();
        for (const Primitive& primitive : scene_.meshes[static_cast<size_t>(node.mesh)].primitives)
          for (uint32_t i = 0; i < primitive.vertexCount; ++i) {
            const SkinVertex& s = scene_.skinning[primitive.firstVertex + i];
            for (int k = 0; k < 4; ++k)
              if (s.weights[k] > 0.0f && s.joints[k] >= joints)
                error("node '{}': vertex {} of its mesh uses joint {}, but skin '{}' has {}", node.name, i, s.joints[k],
                      scene_.skins[static_cast<size_t>(node.skin)].name, joints);
          }
      }
      if (uses[static_cast<size_t>(node.mesh)] > 1) {  // a copy of the mesh's vertices for this node alone
        --uses[static_cast<size_t>(node.mesh)];
        Mesh copy = scene_.meshes[static_cast<size_t>(node.mesh)];
        for (Primitive& primitive : copy.primitives) {
          uint32_t first = static_cast<uint32_t>(scene_.vertices.size());
          auto copyRange = [&](auto& array) {
            if (array.empty()) return;
            auto begin = array.begin() + primitive.firstVertex;
            std::vector<typename std::decay_t<decltype(array)>::value_type> range(begin, begin + primitive.vertexCount);
            array.insert(array.end(), range.begin(), range.end());
          };
          copyRange(scene_.vertices);
          copyRange(scene_.colors);
          copyRange(scene_.texcoords1);
          copyRange(scene_.skinning);
          primitive.firstVertex = first;
        }
        node.mesh = static_cast<int>(scene_.meshes.size());
        scene_.meshes.push_back(std::move(copy));
      }
      node.dynamic = node.dynamic || !scene_.animations.empty();  // its joints or weights may move it
      scene_.deformedNodes.push_back(index);
    }
    if (scene_.deformedNodes.empty()) return;
    scene_.restVertices = scene_.vertices;
    std::vector<glm::mat4> worlds;
    for (const Node& node : scene_.nodes) worlds.push_back(node.world);
    deformMeshes(scene_, worlds, {});
    scene_.bounds = Bounds{};
    for (int index : scene_.meshNodes) {
      const Node& node = scene_.nodes[static_cast<size_t>(index)];
      for (const Primitive& primitive : scene_.meshes[static_cast<size_t>(node.mesh)].primitives)
        scene_.bounds.extend(transformBounds(primitive.bounds, node.world));
    }
  }

  // glTF animations (3.11): each channel's sampler read into key times and values, checked as the specification
  // requires. Channels that animate morph target weights are skipped (warned by warnAboutWhatIsNotRead).
  void convertAnimations() {
    for (size_t a = 0; a < model_.animations.size(); ++a) {
      const tinygltf::Animation& in = model_.animations[a];
      Animation out;
      out.name = in.name.empty() ? fmt::format("animation{}", a) : in.name;
      bool first = true;
      for (size_t c = 0; c < in.channels.size(); ++c) {
        const tinygltf::AnimationChannel& channel = in.channels[c];
        std::string where = fmt::format("animation '{}' channel {}", out.name, c);
        AnimationChannel ch;
        if (channel.target_path == "translation")
          ch.path = AnimationPath::translation;
        else if (channel.target_path == "rotation")
          ch.path = AnimationPath::rotation;
        else if (channel.target_path == "scale")
          ch.path = AnimationPath::scale;
        else if (channel.target_path == "weights")
          ch.path = AnimationPath::weights;
        else
          error("{} animates '{}', which is not a node property", where, shortened(channel.target_path));
        if (channel.target_node < 0) continue;  // no target: the specification lets extensions name one; nothing moves
        if (static_cast<size_t>(channel.target_node) >= scene_.nodes.size() ||
            static_cast<size_t>(channel.target_node) >= model_.nodes.size())
          error("{} targets node {}, but the file has {}", where, channel.target_node, model_.nodes.size());
        if (channel.target_path != "weights" &&
            model_.nodes[static_cast<size_t>(channel.target_node)].matrix.size() == 16)
          error("{} animates node '{}', which has a matrix (glTF animates only nodes given by TRS)", where,
                scene_.nodes[static_cast<size_t>(channel.target_node)].name);
        ch.node = channel.target_node;
        if (channel.sampler < 0 || static_cast<size_t>(channel.sampler) >= in.samplers.size())
          error("{} refers to sampler {}, but the animation has {}", where, channel.sampler, in.samplers.size());
        const tinygltf::AnimationSampler& sampler = in.samplers[static_cast<size_t>(channel.sampler)];
        if (sampler.interpolation == "STEP")
          ch.interpolation = Interpolation::step;
        else if (sampler.interpolation == "CUBICSPLINE")
          ch.interpolation = Interpolation::cubicSpline;
        else if (sampler.interpolation == "LINEAR" || sampler.interpolation.empty())
          ch.interpolation = Interpolation::linear;
        else
          error("{}: interpolation '{}' is not STEP, LINEAR or CUBICSPLINE", where, shortened(sampler.interpolation));
        AccessorView input = view(sampler.input, where + " input", TINYGLTF_TYPE_SCALAR);
        if (input.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) error("{}: its key times are not floats", where);
        if (input.count == 0) error("{} has no keys", where);
        size_t perKey = ch.interpolation == Interpolation::cubicSpline ? 3 : 1;
        if (ch.path == AnimationPath::weights) {
          const Node& target = scene_.nodes[static_cast<size_t>(ch.node)];
          ch.weightCount = target.mesh >= 0 ? scene_.meshes[static_cast<size_t>(target.mesh)].weights.size() : 0;
          if (ch.weightCount == 0)
            error("{} animates the weights of node '{}', which has no morph targets", where, target.name);
          AccessorView output = view(sampler.output, where + " output", TINYGLTF_TYPE_SCALAR);
          if (output.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT ||
              (output.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !output.normalized))
            error("{}: its weights are neither floats nor normalized integers", where);
          if (output.count != input.count * perKey * ch.weightCount)
            error("{} has {} key times but {} weights ({} expected: {} morph targets)", where, input.count,
                  output.count, input.count * perKey * ch.weightCount, ch.weightCount);
          ch.weights.resize(output.count);
          for (size_t k = 0; k < output.count; ++k) {
            ch.weights[k] = output.component(k, 0);
            if (!std::isfinite(ch.weights[k])) error("{}: weight {} is not finite", where, k);
          }
        }
        ch.times.resize(input.count);
        for (size_t k = 0; k < input.count; ++k) {
          ch.times[k] = input.component(k, 0);
          if (!std::isfinite(ch.times[k]) || (k > 0 && !(ch.times[k] > ch.times[k - 1])))
            error("{}: key time {} ({}) is not finite and greater than the one before", where, k, ch.times[k]);
        }
        bool rotation = ch.path == AnimationPath::rotation;
        AccessorView output =
            ch.path == AnimationPath::weights
                ? AccessorView{}
                : view(sampler.output, where + " output", rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3);
        if (ch.path != AnimationPath::weights) {
          if (!rotation && output.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            error("{}: its {} values are not floats", where, channel.target_path);
          if (rotation && output.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !output.normalized)
            error("{}: its rotations are integers that are not normalized", where);
          if (output.count != input.count * perKey)
            error("{} has {} key times but {} values ({} expected)", where, input.count, output.count,
                  input.count * perKey);
        }
        ch.values.resize(output.count);
        for (size_t k = 0; k < output.count; ++k) {
          glm::vec4 v(0.0f);
          for (int i = 0; i < (rotation ? 4 : 3); ++i) v[i] = output.component(k, i);
          if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z) || !std::isfinite(v.w))
            error("{}: value {} is not finite", where, k);
          // A key rotation must be a rotation; cubic-spline tangents need not be unit length.
          bool key = perKey == 1 || k % 3 == 1;
          if (rotation && key && !(glm::length(v) > 1e-6f)) error("{}: value {} is not a rotation", where, k);
          ch.values[k] = v;
        }
        out.start = first ? ch.times.front() : std::min(out.start, ch.times.front());
        out.end = first ? ch.times.back() : std::max(out.end, ch.times.back());
        first = false;
        out.channels.push_back(std::move(ch));
      }
      if (!out.channels.empty()) scene_.animations.push_back(std::move(out));
    }
  }

  // The voxel volume is fitted to scene.bounds: they hold what animated nodes cover at every key time (and halfway
  // between keys, where a rotation sweeps furthest from both), so an animated model stays inside.
  void extendBoundsOverAnimations() {
    size_t deformedCount = 0;
    for (int index : scene_.deformedNodes)
      for (const Primitive& p :
           scene_.meshes[static_cast<size_t>(scene_.nodes[static_cast<size_t>(index)].mesh)].primitives)
        deformedCount += p.vertexCount;
    for (size_t a = 0; a < scene_.animations.size(); ++a) {
      std::vector<float> times;
      for (const AnimationChannel& channel : scene_.animations[a].channels)
        for (size_t k = 0; k < channel.times.size(); ++k) {
          times.push_back(channel.times[k]);
          if (k + 1 < channel.times.size()) times.push_back(0.5f * (channel.times[k] + channel.times[k + 1]));
        }
      std::sort(times.begin(), times.end());
      times.erase(std::unique(times.begin(), times.end()), times.end());
      // Long animations (or many, or large deformed meshes): evenly spaced poses, ends included, at most
      // kMaxBoundsPoses over the file and kMaxBoundsVertices deformed vertices.
      size_t poses = std::max<size_t>(kMaxBoundsPoses / scene_.animations.size(), 2);
      if (deformedCount > 0)
        poses = std::max<size_t>(std::min(poses, kMaxBoundsVertices / scene_.animations.size() / deformedCount), 2);
      if (times.size() > poses) {
        std::vector<float> kept;
        for (size_t i = 0; i < poses; ++i) kept.push_back(times[i * (times.size() - 1) / (poses - 1)]);
        times = std::move(kept);
      }
      for (float t : times) {
        std::vector<glm::mat4> worlds = animatedWorlds(scene_, static_cast<int>(a), t);
        std::vector<std::vector<float>> weights = animatedWeights(scene_, static_cast<int>(a), t);
        for (int index : scene_.meshNodes) {
          const Node& node = scene_.nodes[static_cast<size_t>(index)];
          if (!node.dynamic) continue;
          const glm::mat4& world = worlds[static_cast<size_t>(index)];
          if (std::find(scene_.deformedNodes.begin(), scene_.deformedNodes.end(), index) !=
              scene_.deformedNodes.end()) {
            for (const Vertex& v : deformedVertices(scene_, index, worlds, weights))
              scene_.bounds.extend(glm::vec3(world * glm::vec4(v.position, 1.0f)));
            continue;
          }
          for (const Primitive& primitive : scene_.meshes[static_cast<size_t>(node.mesh)].primitives)
            scene_.bounds.extend(transformBounds(primitive.bounds, world));
        }
      }
    }
  }
  static constexpr size_t kMaxBoundsPoses = 1024;
  static constexpr size_t kMaxMorphTargets = 256;
  static constexpr size_t kMaxMorphDeltas = size_t{1} << 25;  // 768 MiB of displacements
  static constexpr size_t kMaxBoundsVertices = size_t{1} << 24;

  // What the file holds that Lucent does not read yet says so, once per kind (docs/GLTF.md): an extension it uses
  // (a required one was refused before parsing).
  void warnAboutWhatIsNotRead() const {
    for (const std::string& extension : model_.extensionsUsed)
      if (!kSupportedExtensions.count(extension))
        log(LogLevel::warning, "{}: uses extension {}, which Lucent does not read: ignored", file_,
            shortened(extension));
  }

  // The default sun's illuminance (lux) and the share of the light it would bring that a file's emitters must give
  // off for the file to count as lit by them (addDefaultSunIfUnlit).
  static constexpr float kDefaultSunLux = 3.0f;
  static constexpr double kEmittersLightTheScene = 0.1;

  // The luminous power the drawn emissive surfaces give off (lumens in the engine's units: pi x the mean emitted
  // luminance x world-space area, one-sided Lambertian emitters). An emissive texture (sRGB-encoded, glTF 2.0 3.9.3)
  // is read where the surface's texcoords put it: at six points of each triangle (the nearest texel, through the
  // texture's transform and wrap modes), so a texture of which the mesh shows one corner counts only that corner. A
  // primitive of more than 2^17 triangles is read at every k-th triangle, weighted by the area of all.
  double emittedPower() const {
    static constexpr std::array<glm::vec2, 6> kPoints = {glm::vec2(1.0f / 6, 1.0f / 6), glm::vec2(4.0f / 6, 1.0f / 6),
                                                         glm::vec2(1.0f / 6, 4.0f / 6), glm::vec2(1.0f / 3, 1.0f / 3),
                                                         glm::vec2(1.0f / 2, 1.0f / 4), glm::vec2(1.0f / 4, 1.0f / 2)};
    const std::array<float, 256>& decode = srgbByteToLinear();
    double power = 0.0;
    for (int index : scene_.meshNodes) {
      const Node& node = scene_.nodes[static_cast<size_t>(index)];
      for (const Primitive& primitive : scene_.meshes[static_cast<size_t>(node.mesh)].primitives) {
        if (primitive.material < 0) continue;
        const Material& material = scene_.materials[static_cast<size_t>(primitive.material)];
        if (!material.emits()) continue;
        glm::dvec3 factor = glm::dvec3(material.emissiveFactor) * static_cast<double>(material.emissiveStrength);
        const TextureRef& texture = material.emissive;
        const Image* image = texture.valid() && static_cast<size_t>(texture.image) < scene_.images.size()
                                 ? &scene_.images[static_cast<size_t>(texture.image)]
                                 : nullptr;
        if (image && (image->width <= 0 || image->height <= 0 ||
                      image->rgba.size() < 4 * static_cast<size_t>(image->width) * static_cast<size_t>(image->height)))
          image = nullptr;
        SamplerDesc sampler = texture.sampler >= 0 && static_cast<size_t>(texture.sampler) < scene_.samplers.size()
                                  ? scene_.samplers[static_cast<size_t>(texture.sampler)]
                                  : SamplerDesc{};
        auto texcoord = [&](uint32_t vertex) {
          if (texture.texCoord == 1 && !scene_.texcoords1.empty()) return scene_.texcoords1[vertex];
          return texture.texCoord == 1 ? glm::vec2(0.0f) : scene_.vertices[vertex].texcoord;
        };
        auto luminanceAt = [&](glm::vec2 meshUv) {
          glm::dvec3 e = factor;
          if (image) {
            glm::vec2 uv = texture.transformUv(meshUv);
            auto coordinate = [](float x, int n, Wrap wrap) {
              float t = std::isfinite(x) ? std::clamp(x * static_cast<float>(n), -1e9f, 1e9f) : 0.0f;
              return wrapTexel(static_cast<int>(std::floor(t)), n, wrap);
            };
            size_t x = static_cast<size_t>(coordinate(uv.x, image->width, sampler.wrapS));
            size_t y = static_cast<size_t>(coordinate(uv.y, image->height, sampler.wrapT));
            const uint8_t* t = &image->rgba[(y * static_cast<size_t>(image->width) + x) * 4];
            e *= glm::dvec3(decode[t[0]], decode[t[1]], decode[t[2]]);
          }
          return 0.2126 * e.x + 0.7152 * e.y + 0.0722 * e.z;
        };
        size_t triangles = primitive.indexCount / 3, stride = std::max<size_t>(1, triangles >> 17);
        double area = 0.0, sampledArea = 0.0, sampled = 0.0;
        for (size_t t = 0; t < triangles; ++t) {
          uint32_t v[3];
          glm::dvec3 p[3];
          for (uint32_t k = 0; k < 3; ++k) {
            v[k] = primitive.firstVertex + scene_.indices[primitive.firstIndex + 3 * t + k];
            p[k] = glm::dvec3(node.world * glm::vec4(scene_.vertices[v[k]].position, 1.0f));
          }
          double a = 0.5 * glm::length(glm::cross(p[1] - p[0], p[2] - p[0]));
          area += a;
          if (t % stride != 0) continue;
          double mean = 0.0;
          if (image) {
            glm::vec2 uv[3] = {texcoord(v[0]), texcoord(v[1]), texcoord(v[2])};
            for (glm::vec2 b : kPoints) mean += luminanceAt((1.0f - b.x - b.y) * uv[0] + b.x * uv[1] + b.y * uv[2]);
            mean /= static_cast<double>(kPoints.size());
          } else {
            mean = luminanceAt(glm::vec2(0.0f));
          }
          sampled += a * mean;
          sampledArea += a;
        }
        if (sampledArea > 0.0) power += glm::pi<double>() * sampled / sampledArea * area;
      }
    }
    return power;
  }

  // A file that brings no light would render black; glTF viewers light such files with a default. Lucent's: one
  // directional sun of 3 lux, white, from 50 degrees above the horizon and 15 degrees round from +Z towards +X (over
  // the shoulder of the framing camera, render/camera.h), shadowed like any light. A file brings light when it has a
  // punctual light, or when its emissive surfaces give off at least a tenth of what the sun would bring onto the
  // scene's bounds (its illuminance times the bounds' area seen from the sun): emitters that give less leave the image
  // more than 3.3 stops darker than the sun would (DamagedHelmet's glowing details: 0.5 %). The sun is part of
  // the scene, so `lucent reference` sees the same light; one line says so, with the emitters' share.
  void addDefaultSunIfUnlit() {
    if (!scene_.lightNodes.empty()) return;
    if (scene_.meshNodes.empty()) return;
    const float azimuth = glm::radians(15.0f), elevation = glm::radians(50.0f);
    glm::vec3 towardsSun(std::sin(azimuth) * std::cos(elevation), std::sin(elevation),
                         std::cos(azimuth) * std::cos(elevation));
    glm::dvec3 extent = glm::dvec3(scene_.bounds.max - scene_.bounds.min);
    double seenArea = std::abs(towardsSun.x) * extent.y * extent.z + std::abs(towardsSun.y) * extent.x * extent.z +
                      std::abs(towardsSun.z) * extent.x * extent.y;
    double emitted = emittedPower(), sunPower = kDefaultSunLux * seenArea;
    if (emitted > 0.0 && emitted >= kEmittersLightTheScene * sunPower) return;
    Light sun;
    sun.name = kDefaultSunName;
    sun.type = LightType::directional;
    sun.intensity = kDefaultSunLux;
    scene_.lights.push_back(sun);
    // A glTF light shines along its node's -Z: the node's Z axis points at the sun.
    glm::vec3 z = towardsSun, x = glm::normalize(glm::cross(glm::vec3(0, 1, 0), z)), y = glm::cross(z, x);
    Node node;
    node.name = sun.name;
    node.light = static_cast<int>(scene_.lights.size()) - 1;
    node.local = node.world = glm::mat4(glm::vec4(x, 0), glm::vec4(y, 0), glm::vec4(z, 0), glm::vec4(0, 0, 0, 1));
    scene_.nodes.push_back(node);
    int index = static_cast<int>(scene_.nodes.size()) - 1;
    scene_.roots.push_back(index);
    scene_.lightNodes.push_back(index);
    // Its sky: what a sunlit surface's shadowed side sees outdoors (scene/environment.h).
    scene_.environment = skyEnvironment(towardsSun, kDefaultSunLux);
    if (emitted > 0.0)
      log(LogLevel::info,
          "{}: its emissive surfaces give off {:.2g} % of the light a sun would bring: lit by Lucent's default sun and "
          "sky too (3 lux from 50 degrees up)",
          file_, 100.0 * emitted / sunPower);
    else
      log(LogLevel::info,
          "{}: the file brings no light: lit by Lucent's default sun and sky (3 lux from 50 degrees up)", file_);
  }

  const tinygltf::Model& model_;
  std::string file_;
  GltfOptions options_;
  Scene scene_;
  int defaultMaterial_ = -1;
  int readsTexcoords1_ = -1;                        // readsTexcoords1(): -1 not yet known
  mutable std::deque<std::vector<uint8_t>> dense_;  // sparse accessors' elements (sparseView), kept while importing
};

// What can be refused before tinygltf parses the file: nesting too deep for it, extensions Lucent does not read.
// Returns the file's bytes as tinygltf should read them where they differ (compressed geometry,
// scene/gltf_compression.h), else an empty string.
std::string checkBeforeParsing(bool binary, const std::string& bytes, const std::string& name) {
  std::string_view json = jsonText(binary, bytes);
  auto [depth, at] = jsonDepth(json);
  if (depth > kMaxJsonDepth)
    fail("{}: JSON nests {} levels deep (at byte {}); Lucent reads at most {}", name, depth, at, kMaxJsonDepth);
  nlohmann::json document = nlohmann::json::parse(json, nullptr, false);
  if (!document.is_object()) return {};  // tinygltf says what is wrong
  checkGltfTypes(document, name);
  auto required = document.find("extensionsRequired");
  if (required != document.end() && required->is_array())
    for (const nlohmann::json& extension : *required)
      if (extension.is_string() && !kSupportedExtensions.count(extension.get<std::string>()))
        fail("{}: requires unsupported extension {}", name, shortened(extension.get<std::string>()));
  return preparedForTinygltf(binary, bytes, document);
}

Scene importModel(bool binary, const std::string& bytes, const std::string& name, const GltfOptions& options,
                  const std::filesystem::path& baseDir) {
  std::string prepared = checkBeforeParsing(binary, bytes, name);
  const std::string& input = prepared.empty() ? bytes : prepared;
  tinygltf::TinyGLTF gltf;
  ImageLoaderContext context{name};
  gltf.SetImageLoader(decodeImageForTinygltf, &context);
  std::error_code ec;
  FileAccess access{std::filesystem::weakly_canonical(std::filesystem::absolute(baseDir.empty() ? "." : baseDir), ec),
                    baseDir.string(),
                    {}};
  gltf.SetFsCallbacks({sceneFileExists, keepFilePath, readSceneFile, writeNothing, &access});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = binary
                ? gltf.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(input.data()),
                                            static_cast<unsigned int>(input.size()), baseDir.string())
                : gltf.LoadASCIIFromString(&model, &err, &warn, input.data(), static_cast<unsigned int>(input.size()),
                                           baseDir.string());
  if (!access.refused.empty()) fail("{}: {}", name, access.refused);
  if (!ok) {
    std::string message = firstLine(err);
    if (message.find("json.exception.parse_error") != std::string::npos) message = "not valid JSON: " + message;
    // The image loader's messages already name the file.
    if (message.rfind(name, 0) == 0) throw Error(message);
    fail("{}: {}", name, message);
  }
  decompressModel(model, name);
  Scene scene = Importer(model, name, options).run();
  return scene;
}

}  // namespace

Bounds transformBounds(const Bounds& local, const glm::mat4& transform) {
  Bounds out;
  if (local.empty()) return out;
  for (int corner = 0; corner < 8; ++corner) {
    glm::vec3 p((corner & 1) ? local.max.x : local.min.x, (corner & 2) ? local.max.y : local.min.y,
                (corner & 4) ? local.max.z : local.min.z);
    out.extend(glm::vec3(transform * glm::vec4(p, 1.0f)));
  }
  return out;
}

size_t Scene::triangleCount() const {
  size_t triangles = 0;
  for (int node : meshNodes)
    for (const Primitive& primitive : meshes[static_cast<size_t>(nodes[static_cast<size_t>(node)].mesh)].primitives)
      triangles += primitive.indexCount / 3;
  return triangles;
}

Scene loadGltf(const std::filesystem::path& path, const GltfOptions& options) {
  std::string bytes = readFile(path);
  bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (!binary && path.extension() == ".glb") fail("{}: not a binary glTF file (no 'glTF' header)", path.string());
  Scene scene = importModel(binary, bytes, path.string(), options, path.parent_path());
  scene.name = path.stem().string();
  scene.source = path.string();
  return scene;
}

Scene loadGltfFromMemory(const std::string& bytes, const std::string& name, const std::filesystem::path& baseDir,
                         const GltfOptions& options) {
  bool binary = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  Scene scene = importModel(binary, bytes, name, options, baseDir);
  scene.name = std::filesystem::path(name).stem().string();
  scene.source = name;
  return scene;
}

Scene loadDefaultScene(const GltfOptions& options) {
  const auto& files = embedded::files();
  auto it = files.find("assets/cornell_box.gltf");
  LUCENT_ASSERT(it != files.end());
  Scene scene = loadGltfFromMemory(std::string(it->second), "cornell_box.gltf", "", options);
  scene.source = "<built-in>";
  return scene;
}

void generateNormals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices) {
  for (Vertex& v : vertices) v.normal = glm::vec3(0.0f);
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    Vertex& a = vertices[indices[i]];
    Vertex& b = vertices[indices[i + 1]];
    Vertex& c = vertices[indices[i + 2]];
    glm::vec3 n = glm::cross(b.position - a.position, c.position - a.position);  // length = 2 * area
    a.normal += n, b.normal += n, c.normal += n;
  }
  for (Vertex& v : vertices) {
    float length = glm::length(v.normal);
    v.normal = length > 0.0f && std::isfinite(length) ? v.normal / length : glm::vec3(0, 0, 1);
  }
}

void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices) {
  std::vector<glm::vec3> tangents(vertices.size(), glm::vec3(0.0f)), bitangents(vertices.size(), glm::vec3(0.0f));
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    uint32_t ia = indices[i], ib = indices[i + 1], ic = indices[i + 2];
    glm::vec3 e1 = vertices[ib].position - vertices[ia].position, e2 = vertices[ic].position - vertices[ia].position;
    glm::vec2 d1 = vertices[ib].texcoord - vertices[ia].texcoord, d2 = vertices[ic].texcoord - vertices[ia].texcoord;
    float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-20f) continue;
    float r = 1.0f / det;
    glm::vec3 t = (e1 * d2.y - e2 * d1.y) * r, b = (e2 * d1.x - e1 * d2.x) * r;
    for (uint32_t v : {ia, ib, ic}) tangents[v] += t, bitangents[v] += b;
  }
  for (size_t v = 0; v < vertices.size(); ++v) {
    glm::vec3 n = vertices[v].normal;
    glm::vec3 t = tangents[v] - n * glm::dot(n, tangents[v]);
    float length = glm::length(t);
    if (!(length > 1e-12f) || !std::isfinite(length)) {
      // No usable UV gradient: any unit vector perpendicular to n.
      t = std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0)) : glm::cross(n, glm::vec3(0, 1, 0));
      length = glm::length(t);
    }
    t /= length;
    float sign = glm::dot(glm::cross(n, t), bitangents[v]) < 0.0f ? -1.0f : 1.0f;
    vertices[v].tangent = glm::vec4(t, sign);
  }
}

}  // namespace lucent
