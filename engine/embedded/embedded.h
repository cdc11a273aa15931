// Files compiled into the engine at build time (cmake/EmbedFiles.cmake): every glsl/ file and the built-in default
// scene, keyed by their path from the repository root ("glsl/passes/lighting.comp", "assets/cornell_box.gltf").
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace lucent::embedded {

const std::map<std::string, std::string_view>& files();

}  // namespace lucent::embedded
