#include "scene/gltf_compression.h"

#include <fmt/format.h>
#include <meshoptimizer.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>
#include <vector>

#include "core/error.h"

namespace lucent {
namespace {

constexpr const char* kMeshopt = "EXT_meshopt_compression";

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

  tinygltf::Model& model_;
  const std::string& file_;
  size_t decoded_ = 0;
};

}  // namespace

std::string withStandInFallbackBuffers(bool binary, const std::string& bytes, nlohmann::json& document) {
  auto buffers = document.find("buffers");
  if (buffers == document.end() || !buffers->is_array()) return {};
  bool changed = false;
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
