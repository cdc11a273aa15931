// Compressed glTF geometry: EXT_meshopt_compression buffer views and KHR_draco_mesh_compression primitives, decoded
// into plain buffers before the loader reads the model (docs/GLTF.md), through Debian's meshoptimizer and Draco
// (draco/draco_mesh.h).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace tinygltf {
class Model;
}

namespace lucent {

// What tinygltf refuses in compressed files, changed before it parses them:
// - an EXT_meshopt_compression fallback buffer (extensions.EXT_meshopt_compression.fallback) may have no uri: its
//   bytes exist only compressed. Each becomes a stand-in of four zero bytes (every buffer view on it is decoded from
//   the compressed data; one that is not reads outside the stand-in and is refused);
// - a KHR_draco_mesh_compression primitive's indices accessor has no bufferView: it is given the extension's (which
//   decompressModel replaces with the decoded indices).
// Returns the file's bytes with `document` (its parsed JSON) so changed, or an empty string when nothing changed.
std::string preparedForTinygltf(bool binary, const std::string& bytes, nlohmann::json& document);

// Decodes every EXT_meshopt_compression buffer view and KHR_draco_mesh_compression primitive of `model` into new
// buffers, pointing the views and accessors at them; refuses (throws Error naming `file`, the view or primitive and
// the problem) compressed data that does not decode or does not match its accessors. At most kMaxDecodedBytes are
// decoded a file.
void decompressModel(tinygltf::Model& model, const std::string& file);

inline constexpr size_t kMaxDecodedBytes = size_t{1} << 31;

}  // namespace lucent
