// KHR_draco_mesh_compression's decoder: Draco behind a shared library of its own (lucent_draco, engine/draco) that
// exports only this interface. Debian's libdraco carries its own tinygltf and stb, of other versions than the
// loader's; linked into the engine directly, their symbols took libtinygltf's place and every file load crashed
// (docs/HISTORY.md). Inside lucent_draco they bind locally and nothing outside sees them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace lucent {

// glTF 2.0 accessor component types (5.1.1 accessor.componentType).
enum class DracoComponent : int {
  byte = 5120,
  unsignedByte = 5121,
  short_ = 5122,
  unsignedShort = 5123,
  unsignedInt = 5125,
  float_ = 5126,
};

// A decoded Draco mesh: its points (each with a value of every attribute) and triangles of points.
class DracoMesh {
 public:
  virtual ~DracoMesh() = default;
  virtual uint32_t points() const = 0;
  virtual uint32_t faces() const = 0;
  virtual uint32_t corner(uint32_t face, int k) const = 0;  // the point at corner k (0..2) of face `face`
  // The values of the attribute with Draco unique id `id` at every point, `components` of them each converted to
  // `type`, written to `out` (points() x components x the type's size); false with *error set when the mesh has no
  // such attribute, the attribute fewer components, or a value does not convert.
  virtual bool attribute(uint32_t id, DracoComponent type, int components, unsigned char* out,
                         std::string* error) const = 0;
};

// The mesh encoded in size bytes at data, or nullptr with *error set when they do not decode as one.
__attribute__((visibility("default"))) std::unique_ptr<DracoMesh> decodeDracoMesh(const unsigned char* data,
                                                                                  size_t size, std::string* error);

}  // namespace lucent
