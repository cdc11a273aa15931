// glTF 2.0 import (.gltf and .glb) through tinygltf, images decoded through engine/scene/image_io. Every problem
// in the file becomes a lucent::Error whose message starts with the file's path.
#pragma once

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace lucent {

// The light a file without enough light of its own gets (a directional sun): its name, in Scene::lights.
inline constexpr const char* kDefaultSunName = "Lucent default sun";

struct GltfOptions {
  // A file without enough light of its own gets kDefaultSunName; off when the caller lights it (an environment map).
  bool defaultSun = true;
};

Scene loadGltf(const std::filesystem::path& path, const GltfOptions& options = {});
// `bytes` is a whole .gltf (JSON) or .glb (it starts with "glTF") file; `name` is used in messages and as the scene's
// name; external files are read from inside `baseDir` only.
Scene loadGltfFromMemory(const std::string& bytes, const std::string& name, const std::filesystem::path& baseDir,
                         const GltfOptions& options = {});
// The built-in default scene (assets/cornell_box.gltf, compiled into the executable).
Scene loadDefaultScene(const GltfOptions& options = {});

// Fills normals (area-weighted face normals) and tangents (from UV derivatives, Gram-Schmidt) when missing.
void generateNormals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);
void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);

}  // namespace lucent
