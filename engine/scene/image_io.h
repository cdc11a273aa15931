// Image decoding and writing behind one interface. Two builds: OpenImageIO (the default) and stb_image + tinyexr
// (the GPU-machine bundle, where OIIO's ~340 MB of libraries do not fit the 64 MiB transfer limit).
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace lucent {

// The sRGB transfer function (IEC 61966-2-1) and its inverse; inputs clamped to [0, 1], NaN read as 0.
float srgbEncode(float linear);
float srgbDecode(float encoded);
// The 256 sRGB-encoded byte values, decoded, as the GPU's sRGB texture formats decode them.
const std::array<float, 256>& srgbByteToLinear();

// Decodes an encoded image (PNG, JPEG, ...) from memory into 8-bit RGBA. Throws Error naming `name`.
Image decodeImage(const uint8_t* bytes, size_t size, const std::string& name);

// Linear float RGBA image, row 0 at the top.
struct ImageRGBA32F {
  int width = 0, height = 0;
  std::vector<float> pixels;  // width * height * 4
};
// 8-bit RGBA image, row 0 at the top.
struct ImageRGBA8 {
  int width = 0, height = 0;
  std::vector<uint8_t> pixels;
};

void writeExr(const std::filesystem::path& path, const ImageRGBA32F& image);  // half-float RGBA EXR
void writePng(const std::filesystem::path& path, const ImageRGBA8& image);
ImageRGBA8 readPng(const std::filesystem::path& path);
ImageRGBA32F readExr(const std::filesystem::path& path);
// A linear float image: OpenEXR, or Radiance RGBE (.hdr).
ImageRGBA32F readFloatImage(const std::filesystem::path& path);
const char* imageBackendName();

}  // namespace lucent
