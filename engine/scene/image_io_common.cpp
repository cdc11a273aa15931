#include "scene/image_io_common.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "scene/image_io.h"

namespace lucent {

namespace {
uint32_t bigEndian32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
}  // namespace

float srgbEncode(float linear) {
  float x = std::isnan(linear) ? 0.0f : std::clamp(linear, 0.0f, 1.0f);
  return x <= 0.0031308f ? 12.92f * x : 1.055f * std::pow(x, 1.0f / 2.4f) - 0.055f;
}

float srgbDecode(float encoded) {
  float x = std::isnan(encoded) ? 0.0f : std::clamp(encoded, 0.0f, 1.0f);
  return x <= 0.04045f ? x / 12.92f : std::pow((x + 0.055f) / 1.055f, 2.4f);
}

const std::array<float, 256>& srgbByteToLinear() {
  static const std::array<float, 256> table = [] {
    std::array<float, 256> t{};
    for (int i = 0; i < 256; ++i) {
      double c = i / 255.0;
      t[static_cast<size_t>(i)] = static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    return t;
  }();
  return table;
}

// The decoders allocate what a chunk or the header declares before reading it: libpng took 1.9 GB and seconds for a
// 189-byte file whose tEXt chunk declared 1,936,523,374 bytes. The buffer's size bounds both: every chunk must lie
// inside it, and the scanlines cannot hold more than deflate's largest ratio (1032:1, RFC 1951: a 258-byte match in
// 2 bits) of the compressed IDAT bytes.
void checkPngStructure(const uint8_t* bytes, size_t size, const std::string& name) {
  size_t at = 8;  // after the signature
  uint64_t width = 0, height = 0, bitsPerPixel = 0, compressed = 0;
  bool interlaced = false, ended = false;
  while (!ended) {
    if (size - at < 12) fail("{}: PNG ends inside a chunk header (byte {} of {})", name, at, size);
    uint32_t length = bigEndian32(bytes + at);
    std::string type(reinterpret_cast<const char*>(bytes + at + 4), 4);
    for (char& c : type)
      if (c < 0x20 || c > 0x7e) c = '?';
    if (length > size - at - 12)
      fail("{}: PNG chunk {} at byte {} declares {} bytes, but {} remain", name, type, at, length, size - at - 12);
    const uint8_t* data = bytes + at + 8;
    if (type == "IHDR") {
      if (length != 13) fail("{}: PNG header is {} bytes, not 13", name, length);
      width = bigEndian32(data);
      height = bigEndian32(data + 4);
      int depth = data[8], colour = data[9];
      int channels = colour == 0 || colour == 3 ? 1 : colour == 4 ? 2 : colour == 2 ? 3 : colour == 6 ? 4 : 0;
      if (channels == 0 || (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16))
        fail("{}: PNG header has colour type {} with bit depth {}", name, colour, depth);
      bitsPerPixel = static_cast<uint64_t>(channels) * static_cast<uint64_t>(depth);
      interlaced = data[12] != 0;
    } else if (type == "IDAT") {
      compressed += length;
    }
    ended = type == "IEND";
    at += 12 + static_cast<size_t>(length);
  }
  if (bitsPerPixel == 0) fail("{}: PNG has no header chunk", name);
  // Each row is a filter byte and its packed pixels; Adam7 interlacing splits the image into at most 7 sub-images
  // whose rows add at most 7 filter bytes and 7 partly filled bytes per image row.
  uint64_t scanlines = height * (1 + (width * bitsPerPixel + 7) / 8) + (interlaced ? height * 14 : 0);
  if (scanlines > 1032 * compressed + 1032)
    fail("{}: PNG of {}x{} needs {} bytes of scanlines, more than its {} compressed bytes can hold", name, width,
         height, scanlines, compressed);
}

// A JPEG's frame header (SOF) declares its size before any decoder allocates it; a 1,061-byte file found by the image
// fuzz target declared 16220 x 23644 pixels, which OpenImageIO allocated (1.1 GB, then out of memory). Entropy-coded
// data spends at least one bit on every 8x8 block of the most densely sampled component (its DC coefficient's code, in
// baseline and progressive scans alike), so the bytes after the header hold at most 8 x 64 = 512 pixels each; twice
// that is allowed. Segments are walked from the start as a decoder does (fill bytes and stray bytes before a marker
// skipped).
void checkJpegStructure(const uint8_t* bytes, size_t size, const std::string& name) {
  size_t at = 2;  // after SOI
  while (at + 1 < size) {
    if (bytes[at] != 0xff) {
      ++at;  // stray byte (libjpeg warns and skips them too)
      continue;
    }
    uint8_t marker = bytes[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x00 || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {  // no length
      at += 2;
      continue;
    }
    if (marker == 0xd9 || marker == 0xda) break;  // end of image, or scan data before any frame header
    if (size - at < 4) break;
    size_t length = (size_t{bytes[at + 2]} << 8) | bytes[at + 3];
    bool frame = marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
    if (frame) {
      if (length < 8 || size - at < 2 + length) fail("{}: JPEG frame header at byte {} is cut short", name, at);
      uint64_t height = (uint64_t{bytes[at + 5]} << 8) | bytes[at + 6];
      uint64_t width = (uint64_t{bytes[at + 7]} << 8) | bytes[at + 8];
      uint64_t after = size - at - 2 - length;
      if (width * height > 1024 * after + 4096)
        fail("{}: JPEG of {}x{} cannot be held by the {} bytes that follow its header", name, width, height, after);
      return;
    }
    at += 2 + length;
  }
  fail("{}: JPEG has no frame header", name);
}

}  // namespace lucent
