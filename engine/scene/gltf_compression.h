// Compressed glTF geometry: EXT_meshopt_compression buffer views, decoded into plain buffers before the loader reads
// the model (docs/GLTF.md), through Debian's meshoptimizer.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace tinygltf {
class Model;
}

namespace lucent {

// An EXT_meshopt_compression fallback buffer (extensions.EXT_meshopt_compression.fallback) may have no uri: its
// bytes exist only compressed. tinygltf refuses such a buffer, so before it parses the file each one becomes a
// stand-in of four zero bytes (every buffer view on it is decoded from the compressed data; one that is not reads
// outside the stand-in and is refused). Returns the file's bytes with `document` (its parsed JSON) so changed, or
// an empty string when the file has no such buffer.
std::string withStandInFallbackBuffers(bool binary, const std::string& bytes, nlohmann::json& document);

// Decodes every EXT_meshopt_compression buffer view of `model` into a new buffer and points the view at it; refuses
// (throws Error naming `file`, the view and the problem) data that does not decode or does not fit its view. At most
// kMaxDecodedBytes are decoded a file.
void decompressModel(tinygltf::Model& model, const std::string& file);

inline constexpr size_t kMaxDecodedBytes = size_t{1} << 31;

}  // namespace lucent
