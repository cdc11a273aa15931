// Draco's encoder for the compression tests, in a shared library of its own for the reason engine/draco/draco_mesh.h
// gives for the decoder.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace lucent::test {

// A Draco mesh of triangles given by their corners (x, y, z, u, v; three a triangle), positions quantized to
// positionBits and texcoords to texcoordBits; the two attributes' unique ids in *positionId and *texcoordId. Empty
// when Draco does not encode it.
__attribute__((visibility("default"))) std::string encodeDracoTriangles(
    const std::vector<std::array<float, 5>>& corners, int positionBits, int texcoordBits, uint32_t* positionId,
    uint32_t* texcoordId);

}  // namespace lucent::test
