// The JSON types of the glTF 2.0 properties Lucent reads (the specification's schema, its "type", "minimum" of 0
// for indices and the fixed array lengths), checked before tinygltf parses the file: tinygltf skips a property of
// the wrong type and uses its default, so a file with "mesh": "0" or "translation": "1 2 3" rendered something other
// than what it says, without a word. Properties Lucent does not read (extensions, extras, animations' contents) are
// not checked here.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace lucent {

// Throws an Error naming `file`, the property's path (e.g. nodes[3].translation) and the type it must have.
void checkGltfTypes(const nlohmann::json& document, const std::string& file);

}  // namespace lucent
