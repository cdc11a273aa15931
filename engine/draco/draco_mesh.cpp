#include "draco/draco_mesh.h"

#include <draco/compression/decode.h>

#include <cstring>

namespace lucent {
namespace {

class DecodedMesh final : public DracoMesh {
 public:
  explicit DecodedMesh(std::unique_ptr<draco::Mesh> mesh) : mesh_(std::move(mesh)) {}

  uint32_t points() const override { return mesh_->num_points(); }
  uint32_t faces() const override { return mesh_->num_faces(); }
  uint32_t corner(uint32_t face, int k) const override {
    return mesh_->face(draco::FaceIndex(face))[static_cast<size_t>(k)].value();
  }

  bool attribute(uint32_t id, DracoComponent type, int components, unsigned char* out,
                 std::string* error) const override {
    const draco::PointAttribute* attribute = mesh_->GetAttributeByUniqueId(id);
    if (!attribute) {
      *error = "the mesh has no attribute " + std::to_string(id);
      return false;
    }
    if (components < 1 || components > 16 || attribute->num_components() < components) {
      *error = "the mesh's attribute has " + std::to_string(attribute->num_components()) + " components, not " +
               std::to_string(components);
      return false;
    }
    switch (type) {
      case DracoComponent::float_:
        return convert<float>(*attribute, components, out, error);
      case DracoComponent::unsignedByte:
        return convert<uint8_t>(*attribute, components, out, error);
      case DracoComponent::byte:
        return convert<int8_t>(*attribute, components, out, error);
      case DracoComponent::unsignedShort:
        return convert<uint16_t>(*attribute, components, out, error);
      case DracoComponent::short_:
        return convert<int16_t>(*attribute, components, out, error);
      case DracoComponent::unsignedInt:
        return convert<uint32_t>(*attribute, components, out, error);
    }
    *error = "the accessor's component type is not one Draco decodes to";
    return false;
  }

 private:
  template <class T>
  bool convert(const draco::PointAttribute& attribute, int components, unsigned char* out, std::string* error) const {
    T values[16];
    size_t element = sizeof(T) * static_cast<size_t>(components);
    for (draco::PointIndex p(0); p < mesh_->num_points(); ++p) {
      if (!attribute.ConvertValue<T>(attribute.mapped_index(p), static_cast<int8_t>(components), values)) {
        *error = "point " + std::to_string(p.value()) + " does not convert to the accessor's component type";
        return false;
      }
      std::memcpy(out + p.value() * element, values, element);
    }
    return true;
  }

  std::unique_ptr<draco::Mesh> mesh_;
};

}  // namespace

std::unique_ptr<DracoMesh> decodeDracoMesh(const unsigned char* data, size_t size, std::string* error) {
  draco::DecoderBuffer input;
  input.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&input);
  if (!result.ok()) {
    *error = result.status().error_msg_string();
    return nullptr;
  }
  return std::make_unique<DecodedMesh>(std::move(result).value());
}

}  // namespace lucent
