// Helpers shared by the two image I/O backends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace lucent {

// ".png" or ".jpg" from the first bytes, or nullptr when neither (glTF 2.0 core allows only these two).
inline const char* sniffImageExtension(const uint8_t* bytes, size_t size) {
  static const uint8_t png[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a};
  if (size >= 8 && std::memcmp(bytes, png, 8) == 0) return ".png";
  if (size >= 3 && bytes[0] == 0xff && bytes[1] == 0xd8 && bytes[2] == 0xff) return ".jpg";
  return nullptr;
}

// A PNG's chunks lie inside its `size` bytes and its image fits what its compressed data can hold; else an Error
// naming `name` and the chunk or size at fault. Before any decoder allocates what the file declares.
void checkPngStructure(const uint8_t* bytes, size_t size, const std::string& name);
// A JPEG's frame header declares no more pixels than the data after it can code; else an Error naming `name`.
void checkJpegStructure(const uint8_t* bytes, size_t size, const std::string& name);

// Grey, grey+alpha, RGB or RGBA 8-bit texels to RGBA.
inline std::vector<uint8_t> expandToRgba(const uint8_t* raw, int width, int height, int channels) {
  size_t count = static_cast<size_t>(width) * static_cast<size_t>(height);
  std::vector<uint8_t> rgba(count * 4);
  for (size_t i = 0; i < count; ++i) {
    const uint8_t* in = raw + i * static_cast<size_t>(channels);
    uint8_t* out = &rgba[i * 4];
    switch (channels) {
      case 1:
        out[0] = out[1] = out[2] = in[0], out[3] = 255;
        break;
      case 2:
        out[0] = out[1] = out[2] = in[0], out[3] = in[1];
        break;
      case 3:
        out[0] = in[0], out[1] = in[1], out[2] = in[2], out[3] = 255;
        break;
      default:
        std::memcpy(out, in, 4);
        break;
    }
  }
  return rgba;
}

}  // namespace lucent
