#include "scene/image_io_common.h"

#include "core/error.h"

namespace lucent {

namespace {
uint32_t bigEndian32(const uint8_t* p) {
  return (uint32_t{p[0]} << 24) | (uint32_t{p[1]} << 16) | (uint32_t{p[2]} << 8) | uint32_t{p[3]};
}
}  // namespace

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

}  // namespace lucent
