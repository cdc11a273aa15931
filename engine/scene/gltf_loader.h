// glTF 2.0 import (.gltf and .glb) through tinygltf, images decoded through engine/scene/image_io. Every problem
// in the file becomes a lucent::Error whose message starts with the file's path.
#pragma once

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace lucent {

Scene loadGltf(const std::filesystem::path& path);
// `bytes` is a whole .gltf (JSON) or .glb (it starts with "glTF") file; `name` is used in messages and as the scene's
// name; external files are read from inside `baseDir` only.
Scene loadGltfFromMemory(const std::string& bytes, const std::string& name, const std::filesystem::path& baseDir);
// The built-in default scene (assets/cornell_box.gltf, compiled into the executable).
Scene loadDefaultScene();

// Fills normals (area-weighted face normals) and tangents (from UV derivatives, Gram-Schmidt) when missing.
void generateNormals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);
void generateTangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);

}  // namespace lucent
