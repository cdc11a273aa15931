#include "scene/gltf_compression.h"

#include <fmt/format.h>
#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.h"
#include "draco/draco_mesh.h"

namespace lucent {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";
constexpr const char* kDraco = "KHR_draco_mesh_compression";

// A non-negative integer member of an extension object (`fallback` when absent and optional).
size_t integer(const tinygltf::Value& object, const char* name, const std::string& where, bool required,
               size_t fallback = 0) {
  if (!object.Has(name)) {
    if (required) fail("{} has no {}", where, name);
    return fallback;
  }
  const tinygltf::Value& v = object.Get(name);
  double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
  if (!(d >= 0.0 && d <= 9007199254740992.0 && d == std::floor(d)))
    fail("{} {} is not a non-negative integer", where, name);
  return static_cast<size_t>(d);
}

std::string text(const tinygltf::Value& object, const char* name, const std::string& where, const char* fallback) {
  if (!object.Has(name)) return fallback;
  if (!object.Get(name).IsString()) fail("{} {} is not a string", where, name);
  return object.Get(name).Get<std::string>();
}

class Decompressor {
 public:
  Decompressor(tinygltf::Model& model, const std::string& file) : model_(model), file_(file) {}

  void run() {
    for (size_t i = 0; i < model_.bufferViews.size(); ++i) {
      auto it = model_.bufferViews[i].extensions.find(kMeshopt);
      if (it != model_.bufferViews[i].extensions.end()) decodeMeshopt(i, it->second);
    }
    for (size_t m = 0; m < model_.meshes.size(); ++m)
      for (size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
        tinygltf::Primitive& primitive = model_.meshes[m].primitives[p];
        auto it = primitive.extensions.find(kDraco);
        if (it != primitive.extensions.end())
          decodeDraco(primitive, it->second, fmt::format("mesh {} primitive {}", m, p));
      }
  }

 private:
  // Room for `bytes` more decoded bytes, within kMaxDecodedBytes a file.
  void reserve(size_t bytes, const std::string& where) {
    if (bytes > kMaxDecodedBytes - decoded_)
      fail("{}: {} decodes to more than the {} MiB of geometry Lucent decodes a file", file_, where,
           kMaxDecodedBytes >> 20);
    decoded_ += bytes;
  }

  // A new buffer holding `data` and a view of all of it; returns the view's index.
  int addView(std::vector<unsigned char> data, size_t stride) {
    tinygltf::Buffer buffer;
    buffer.data = std::move(data);
    tinygltf::BufferView view;
    view.buffer = static_cast<int>(model_.buffers.size());
    view.byteOffset = 0;
    view.byteLength = buffer.data.size();
    view.byteStride = stride;
    model_.buffers.push_back(std::move(buffer));
    model_.bufferViews.push_back(view);
    return static_cast<int>(model_.bufferViews.size()) - 1;
  }

  // EXT_meshopt_compression: the view's bytes are `count` elements of `byteStride` bytes, compressed in
  // extension.buffer at byteOffset, byteLength, in the mode ATTRIBUTES (vertex codec), TRIANGLES (index codec) or
  // INDICES (index sequence codec), then filtered (OCTAHEDRAL, QUATERNION, EXPONENTIAL or NONE).
  void decodeMeshopt(size_t index, const tinygltf::Value& e) {
    std::string where = fmt::format("{}: bufferView {} {}", file_, index, kMeshopt);
    if (!e.IsObject()) fail("{} is not an object", where);
    size_t buffer = integer(e, "buffer", where, true), offset = integer(e, "byteOffset", where, false);
    size_t length = integer(e, "byteLength", where, true), stride = integer(e, "byteStride", where, true);
    size_t count = integer(e, "count", where, true);
    std::string mode = text(e, "mode", where, ""), filter = text(e, "filter", where, "NONE");
    if (buffer >= model_.buffers.size())
      fail("{} names buffer {}, but the file has {}", where, buffer, model_.buffers.size());
    const std::vector<unsigned char>& source = model_.buffers[buffer].data;
    if (offset > source.size() || length > source.size() - offset)
      fail("{}: bytes {} to {} lie outside buffer {} ({} bytes)", where, offset, offset + length, buffer,
           source.size());
    if (mode == "ATTRIBUTES") {
      if (stride == 0 || stride > 256 || stride % 4 != 0)
        fail("{}: byteStride {} is not a multiple of 4 from 4 to 256", where, stride);
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
      if (stride != 2 && stride != 4) fail("{}: byteStride {} of {} is not 2 or 4", where, stride, mode);
      if (mode == "TRIANGLES" && count % 3 != 0) fail("{}: {} indices are not whole triangles", where, count);
      if (filter != "NONE") fail("{}: filter {} on {}", where, filter, mode);
    } else {
      fail("{}: mode '{}' is not ATTRIBUTES, TRIANGLES or INDICES", where, mode);
    }
    if (count > kMaxDecodedBytes / stride) fail("{}: {} elements of {} bytes are too many", where, count, stride);
    reserve(count * stride, where);
    std::vector<unsigned char> out(count * stride);
    const unsigned char* bytes = source.data() + offset;
    int status = mode == "ATTRIBUTES"  ? meshopt_decodeVertexBuffer(out.data(), count, stride, bytes, length)
                 : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(out.data(), count, stride, bytes, length)
                                       : meshopt_decodeIndexSequence(out.data(), count, stride, bytes, length);
    if (status != 0) fail("{}: the {} data does not decode (meshoptimizer: {})", where, mode, status);
    if (filter == "OCTAHEDRAL") {
      if (stride != 4 && stride != 8) fail("{}: the OCTAHEDRAL filter needs byteStride 4 or 8, not {}", where, stride);
      meshopt_decodeFilterOct(out.data(), count, stride);
    } else if (filter == "QUATERNION") {
      if (stride != 8) fail("{}: the QUATERNION filter needs byteStride 8, not {}", where, stride);
      meshopt_decodeFilterQuat(out.data(), count, stride);
    } else if (filter == "EXPONENTIAL") {
      meshopt_decodeFilterExp(out.data(), count, stride);
    } else if (filter != "NONE") {
      fail("{}: filter '{}' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL", where, filter);
    }
    size_t viewStride = mode == "ATTRIBUTES" ? stride : 0;
    int decoded = addView(std::move(out), viewStride);
    tinygltf::BufferView& view = model_.bufferViews[index];
    view = model_.bufferViews[static_cast<size_t>(decoded)];  // the same bytes through the original index
    view.extensions.erase(kMeshopt);
  }

  // KHR_draco_mesh_compression: the primitive's mesh compressed in one buffer view; `attributes` maps its glTF
  // attribute names to the Draco attributes' unique ids. The decoded faces become the indices accessor's elements and
  // each named attribute its accessor's, converted to the accessor's component type.
  void decodeDraco(tinygltf::Primitive& primitive, const tinygltf::Value& e, const std::string& primitiveName) {
    std::string where = fmt::format("{}: {} {}", file_, primitiveName, kDraco);
    if (!e.IsObject()) fail("{} is not an object", where);
    size_t viewIndex = integer(e, "bufferView", where, true);
    if (viewIndex >= model_.bufferViews.size())
      fail("{} names bufferView {}, but the file has {}", where, viewIndex, model_.bufferViews.size());
    const tinygltf::BufferView& view = model_.bufferViews[viewIndex];
    if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model_.buffers.size())
      fail("{}: bufferView {} names buffer {}, but the file has {}", where, viewIndex, view.buffer,
           model_.buffers.size());
    const std::vector<unsigned char>& source = model_.buffers[static_cast<size_t>(view.buffer)].data;
    if (view.byteOffset > source.size() || view.byteLength > source.size() - view.byteOffset)
      fail("{}: bufferView {} lies outside its buffer", where, viewIndex);
    if (!e.Has("attributes") || !e.Get("attributes").IsObject()) fail("{} has no attributes object", where);
    if (primitive.indices < 0) fail("{}: the primitive has no indices accessor for the decoded faces", where);

    std::string problem;
    std::unique_ptr<DracoMesh> mesh = decodeDracoMesh(source.data() + view.byteOffset, view.byteLength, &problem);
    if (!mesh) fail("{}: the mesh does not decode (Draco: {})", where, problem);
    size_t points = mesh->points(), faces = mesh->faces();

    tinygltf::Accessor& indices = accessor(primitive.indices, where + " indices");
    if (indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indices.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail("{}: the indices accessor is not of unsigned integers", where);
    size_t indexSize =
        static_cast<size_t>(tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(indices.componentType)));
    if (faces > kMaxDecodedBytes / (3 * indexSize)) fail("{}: {} faces are too many", where, faces);
    reserve(faces * 3 * indexSize, where);
    std::vector<unsigned char> indexBytes(faces * 3 * indexSize);
    uint64_t largest = indexSize == 1 ? 0xffu : indexSize == 2 ? 0xffffu : 0xffffffffu;
    for (uint32_t f = 0; f < faces; ++f)
      for (int k = 0; k < 3; ++k) {
        uint32_t value = mesh->corner(f, k);
        if (value >= points || value > largest)
          fail("{}: face {} names point {} of {}, which its indices accessor cannot hold", where, f, value, points);
        std::memcpy(&indexBytes[(3 * size_t{f} + static_cast<size_t>(k)) * indexSize], &value, indexSize);
      }
    int indexView = addView(std::move(indexBytes), 0);
    tinygltf::Accessor& decodedIndices = model_.accessors[static_cast<size_t>(primitive.indices)];
    decodedIndices.bufferView = indexView;
    decodedIndices.byteOffset = 0;
    decodedIndices.count = faces * 3;
    decodedIndices.sparse = {};

    const tinygltf::Value& attributes = e.Get("attributes");
    for (const std::string& name : attributes.Keys()) {
      std::string what = where + " attribute " + name;
      size_t id = integer(attributes, name.c_str(), what, true);
      auto it = primitive.attributes.find(name);
      if (it == primitive.attributes.end()) fail("{}: the primitive has no {} accessor", where, name);
      if (id > 0xffffffffu) fail("{}: the mesh has no attribute {}", what, id);
      tinygltf::Accessor& target = accessor(it->second, what);
      int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(target.type));
      int32_t componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(target.componentType));
      if (components <= 0 || componentSize <= 0 || componentSize > 4)
        fail("{}: the accessor's type or component type is not one Draco decodes to", what);
      size_t element = static_cast<size_t>(components) * static_cast<size_t>(componentSize);
      if (points > kMaxDecodedBytes / element) fail("{}: {} points are too many", what, points);
      reserve(points * element, what);
      std::vector<unsigned char> bytes(points * element);
      if (!mesh->attribute(static_cast<uint32_t>(id), static_cast<DracoComponent>(target.componentType), components,
                           bytes.data(), &problem))
        fail("{}: {}", what, problem);
      int attributeView = addView(std::move(bytes), 0);
      tinygltf::Accessor& decoded = model_.accessors[static_cast<size_t>(it->second)];
      decoded.bufferView = attributeView;
      decoded.byteOffset = 0;
      decoded.count = points;
      decoded.sparse = {};
    }
    primitive.extensions.erase(kDraco);
  }

  tinygltf::Accessor& accessor(int index, const std::string& where) {
    if (index < 0 || static_cast<size_t>(index) >= model_.accessors.size())
      fail("{} names accessor {}, but the file has {}", where, index, model_.accessors.size());
    return model_.accessors[static_cast<size_t>(index)];
  }

  tinygltf::Model& model_;
  const std::string& file_;
  size_t decoded_ = 0;
};

}  // namespace

std::string preparedForTinygltf(bool binary, const std::string& bytes, nlohmann::json& document) {
  bool changed = false;
  // Draco primitives' accessors have no bufferView; tinygltf refuses an indices accessor without one.
  auto meshes = document.find("meshes");
  auto accessors = document.find("accessors");
  if (meshes != document.end() && meshes->is_array() && accessors != document.end() && accessors->is_array())
    for (nlohmann::json& mesh : *meshes) {
      auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
      if (!mesh.is_object() || primitives == mesh.end() || !primitives->is_array()) continue;
      for (nlohmann::json& primitive : *primitives) {
        if (!primitive.is_object() || !primitive.contains("extensions") || !primitive["extensions"].is_object())
          continue;
        auto draco = primitive["extensions"].find(kDraco);
        if (draco == primitive["extensions"].end() || !draco->is_object() || !draco->contains("bufferView")) continue;
        auto indices = primitive.find("indices");
        if (indices == primitive.end() || !indices->is_number_unsigned() || *indices >= accessors->size()) continue;
        nlohmann::json& accessor = (*accessors)[indices->get<size_t>()];
        if (accessor.is_object() && !accessor.contains("bufferView")) {
          accessor["bufferView"] = (*draco)["bufferView"];
          changed = true;
        }
      }
    }
  auto buffers = document.find("buffers");
  if (buffers != document.end() && buffers->is_array())
    for (nlohmann::json& buffer : *buffers) {
      if (!buffer.is_object() || buffer.contains("uri")) continue;
      auto extensions = buffer.find("extensions");
      if (extensions == buffer.end() || !extensions->is_object()) continue;
      auto meshopt = extensions->find(kMeshopt);
      if (meshopt == extensions->end() || !meshopt->is_object()) continue;
      auto fallback = meshopt->find("fallback");
      if (fallback == meshopt->end() || *fallback != true) continue;
      buffer["byteLength"] = 4;
      buffer["uri"] = "data:application/octet-stream;base64,AAAAAA==";
      changed = true;
    }
  if (!changed) return {};
  std::string json = document.dump();
  if (!binary) return json;
  // The .glb container (glTF 2.0, 4.4): the 12-byte header, the JSON chunk (padded with spaces to 4 bytes), then the
  // file's other chunks as they were.
  uint32_t oldLength = 0;
  std::memcpy(&oldLength, bytes.data() + 12, 4);  // the caller found a JSON chunk there
  json.append((4 - json.size() % 4) % 4, ' ');
  std::string rest = bytes.substr(20 + static_cast<size_t>(oldLength));
  std::string out = bytes.substr(0, 12);
  auto put = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  put(static_cast<uint32_t>(json.size()));
  put(0x4E4F534Au);  // "JSON"
  out += json;
  out += rest;
  uint32_t total = static_cast<uint32_t>(out.size());
  std::memcpy(out.data() + 8, &total, 4);
  return out;
}

void decompressModel(tinygltf::Model& model, const std::string& file) { Decompressor(model, file).run(); }

}  // namespace lucent
