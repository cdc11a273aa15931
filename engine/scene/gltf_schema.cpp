#include "scene/gltf_schema.h"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <vector>

#include "core/error.h"

namespace lucent {
namespace {

using nlohmann::json;

// What a property must be. index: an integer >= 0; numbers(n): an array of n numbers (any length when n is 0).
enum class Kind { index, number, boolean, string, object, indices, numbers, objects, indexMap };

struct Shape;
struct Property {
  const char* name;
  Kind kind;
  int length = 0;                // numbers: the array's fixed length, 0 = any
  const Shape* shape = nullptr;  // object, objects: the members' shape
};
struct Shape {
  std::vector<Property> properties;
};

const Shape kTextureInfo{
    {{"index", Kind::index}, {"texCoord", Kind::index}, {"scale", Kind::number}, {"strength", Kind::number}}};
const Shape kPbr{{{"baseColorFactor", Kind::numbers, 4},
                  {"baseColorTexture", Kind::object, 0, &kTextureInfo},
                  {"metallicFactor", Kind::number},
                  {"roughnessFactor", Kind::number},
                  {"metallicRoughnessTexture", Kind::object, 0, &kTextureInfo}}};
const Shape kMaterial{{{"name", Kind::string},
                       {"pbrMetallicRoughness", Kind::object, 0, &kPbr},
                       {"normalTexture", Kind::object, 0, &kTextureInfo},
                       {"occlusionTexture", Kind::object, 0, &kTextureInfo},
                       {"emissiveTexture", Kind::object, 0, &kTextureInfo},
                       {"emissiveFactor", Kind::numbers, 3},
                       {"alphaMode", Kind::string},
                       {"alphaCutoff", Kind::number},
                       {"doubleSided", Kind::boolean}}};
const Shape kPrimitive{
    {{"attributes", Kind::indexMap}, {"indices", Kind::index}, {"material", Kind::index}, {"mode", Kind::index}}};
const Shape kMesh{{{"name", Kind::string}, {"primitives", Kind::objects, 0, &kPrimitive}, {"weights", Kind::numbers}}};
const Shape kNode{{{"name", Kind::string},
                   {"camera", Kind::index},
                   {"mesh", Kind::index},
                   {"skin", Kind::index},
                   {"children", Kind::indices},
                   {"matrix", Kind::numbers, 16},
                   {"rotation", Kind::numbers, 4},
                   {"scale", Kind::numbers, 3},
                   {"translation", Kind::numbers, 3},
                   {"weights", Kind::numbers}}};
const Shape kScene{{{"name", Kind::string}, {"nodes", Kind::indices}}};
const Shape kAccessor{{{"bufferView", Kind::index},
                       {"byteOffset", Kind::index},
                       {"componentType", Kind::index},
                       {"normalized", Kind::boolean},
                       {"count", Kind::index},
                       {"type", Kind::string},
                       {"max", Kind::numbers},
                       {"min", Kind::numbers}}};
const Shape kBufferView{{{"buffer", Kind::index},
                         {"byteOffset", Kind::index},
                         {"byteLength", Kind::index},
                         {"byteStride", Kind::index},
                         {"target", Kind::index}}};
const Shape kBuffer{{{"uri", Kind::string}, {"byteLength", Kind::index}}};
const Shape kImage{{{"uri", Kind::string}, {"mimeType", Kind::string}, {"bufferView", Kind::index}}};
const Shape kTexture{{{"sampler", Kind::index}, {"source", Kind::index}}};
const Shape kSampler{
    {{"magFilter", Kind::index}, {"minFilter", Kind::index}, {"wrapS", Kind::index}, {"wrapT", Kind::index}}};
const Shape kPerspective{
    {{"aspectRatio", Kind::number}, {"yfov", Kind::number}, {"zfar", Kind::number}, {"znear", Kind::number}}};
const Shape kOrthographic{
    {{"xmag", Kind::number}, {"ymag", Kind::number}, {"zfar", Kind::number}, {"znear", Kind::number}}};
const Shape kCamera{{{"type", Kind::string},
                     {"perspective", Kind::object, 0, &kPerspective},
                     {"orthographic", Kind::object, 0, &kOrthographic}}};
const Shape kDocument{{{"scene", Kind::index},
                       {"scenes", Kind::objects, 0, &kScene},
                       {"nodes", Kind::objects, 0, &kNode},
                       {"meshes", Kind::objects, 0, &kMesh},
                       {"materials", Kind::objects, 0, &kMaterial},
                       {"accessors", Kind::objects, 0, &kAccessor},
                       {"bufferViews", Kind::objects, 0, &kBufferView},
                       {"buffers", Kind::objects, 0, &kBuffer},
                       {"images", Kind::objects, 0, &kImage},
                       {"textures", Kind::objects, 0, &kTexture},
                       {"samplers", Kind::objects, 0, &kSampler},
                       {"cameras", Kind::objects, 0, &kCamera},
                       {"animations", Kind::objects},
                       {"skins", Kind::objects}}};

// JSON Schema's "integer" is any number without a fractional part (2.0 too).
bool isIndex(const json& v) {
  if (v.is_number_unsigned()) return true;
  if (v.is_number_integer()) return v.get<int64_t>() >= 0;
  return v.is_number_float() && v.get<double>() >= 0.0 && v.get<double>() == std::floor(v.get<double>());
}

const char* describe(Kind kind) {
  switch (kind) {
    case Kind::index:
      return "an integer >= 0";
    case Kind::number:
      return "a number";
    case Kind::boolean:
      return "true or false";
    case Kind::string:
      return "a string";
    case Kind::object:
      return "an object";
    case Kind::indices:
      return "an array of integers >= 0";
    case Kind::numbers:
      return "an array of numbers";
    case Kind::objects:
      return "an array of objects";
    case Kind::indexMap:
      return "an object of integers >= 0";
  }
  return "";
}

std::string typeName(const json& v) {
  if (v.is_number_float()) return "the number " + v.dump();
  if (v.is_number()) return "the integer " + v.dump();
  std::string text = v.dump();
  if (text.size() > 40) text = text.substr(0, 40) + "...";
  return std::string(v.type_name()) + " " + text;
}

void checkShape(const json& object, const Shape& shape, const std::string& path, const std::string& file);

void checkProperty(const json& v, const Property& p, const std::string& path, const std::string& file) {
  auto wrong = [&](const std::string& detail = "") {
    fail("{}: {} is {}{}; glTF requires {}", file, path, typeName(v), detail,
         p.kind == Kind::numbers && p.length > 0 ? fmt::format("an array of {} numbers", p.length) : describe(p.kind));
  };
  switch (p.kind) {
    case Kind::index:
      if (!isIndex(v)) wrong();
      break;
    case Kind::number:
      if (!v.is_number()) wrong();
      break;
    case Kind::boolean:
      if (!v.is_boolean()) wrong();
      break;
    case Kind::string:
      if (!v.is_string()) wrong();
      break;
    case Kind::object:
      if (!v.is_object()) wrong();
      if (p.shape) checkShape(v, *p.shape, path, file);
      break;
    case Kind::indices:
      if (!v.is_array()) wrong();
      for (const json& e : v)
        if (!isIndex(e)) wrong();
      break;
    case Kind::numbers:
      if (!v.is_array() || (p.length > 0 && v.size() != static_cast<size_t>(p.length)))
        wrong(v.is_array() ? fmt::format(" ({} elements)", v.size()) : "");
      for (const json& e : v)
        if (!e.is_number()) wrong();
      break;
    case Kind::objects:
      if (!v.is_array()) wrong();
      for (size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_object()) fail("{}: {}[{}] is {}; glTF requires an object", file, path, i, typeName(v[i]));
        if (p.shape) checkShape(v[i], *p.shape, fmt::format("{}[{}]", path, i), file);
      }
      break;
    case Kind::indexMap:
      if (!v.is_object()) wrong();
      for (const auto& [key, e] : v.items())
        if (!isIndex(e)) fail("{}: {}.{} is {}; glTF requires an integer >= 0", file, path, key, typeName(e));
      break;
  }
}

void checkShape(const json& object, const Shape& shape, const std::string& path, const std::string& file) {
  for (const Property& p : shape.properties)
    if (auto it = object.find(p.name); it != object.end())
      checkProperty(*it, p, path.empty() ? p.name : path + "." + p.name, file);
}

}  // namespace

void checkGltfTypes(const json& document, const std::string& file) { checkShape(document, kDocument, "", file); }

}  // namespace lucent
