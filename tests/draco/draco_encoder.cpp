#include "draco_encoder.h"

#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>

namespace lucent::test {

std::string encodeDracoTriangles(const std::vector<std::array<float, 5>>& corners, int positionBits, int texcoordBits,
                                 uint32_t* positionId, uint32_t* texcoordId) {
  draco::TriangleSoupMeshBuilder builder;
  int faces = static_cast<int>(corners.size() / 3);
  builder.Start(faces);
  int position = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
  int texcoord = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
  for (int f = 0; f < faces; ++f) {
    const std::array<float, 5>* c = &corners[3 * static_cast<size_t>(f)];
    draco::FaceIndex face(static_cast<uint32_t>(f));
    builder.SetAttributeValuesForFace(position, face, c[0].data(), c[1].data(), c[2].data());
    builder.SetAttributeValuesForFace(texcoord, face, c[0].data() + 3, c[1].data() + 3, c[2].data() + 3);
  }
  std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
  if (!mesh) return {};
  draco::Encoder encoder;
  encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, positionBits);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, texcoordBits);
  draco::EncoderBuffer encoded;
  if (!encoder.EncodeMeshToBuffer(*mesh, &encoded).ok()) return {};
  *positionId = mesh->attribute(position)->unique_id();
  *texcoordId = mesh->attribute(texcoord)->unique_id();
  return std::string(encoded.data(), encoded.size());
}

}  // namespace lucent::test
