// Image I/O through OpenImageIO.
#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>

#include "core/error.h"
#include "core/file.h"
#include "core/log.h"
#include "core/stderr_capture.h"
#include "scene/image_io.h"
#include "scene/image_io_common.h"

namespace lucent {

const char* imageBackendName() { return "OpenImageIO " OIIO_VERSION_STRING; }

namespace {
// A JPEG as OpenImageIO gets it: without its metadata segments (APP1..APP13, APP15: Exif, XMP, ICC, IPTC, ...; and
// comments). Only the pixels are used, and OpenImageIO's IPTC decoder copied past the end of a crafted APP13 segment
// (ASan, found by the image fuzz target). APP0 (JFIF) and APP14 (Adobe: the colour transform) stay; from the first
// scan on everything is copied as it is. A segment before it whose length is impossible (under its own two bytes, or
// past the end) is refused: libjpeg reads on from there and finds the segments after it (a fuzzed APP0 of length 0
// hid an APP13 that reached the IPTC decoder), so nothing after it can be told apart.
std::vector<uint8_t> withoutJpegMetadata(const uint8_t* bytes, size_t size, const std::string& name) {
  std::vector<uint8_t> out(bytes, bytes + std::min<size_t>(size, 2));
  size_t at = 2;
  while (at + 1 < size) {
    if (bytes[at] != 0xff || bytes[at + 1] == 0xff) {  // a stray or fill byte before a marker: dropped, as decoders do
      ++at;
      continue;
    }
    uint8_t marker = bytes[at + 1];
    if (marker == 0xda || marker == 0xd9) break;  // the first scan, or the end: copied as they are
    if (marker == 0x00 || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {  // markers without a length
      out.insert(out.end(), bytes + at, bytes + at + 2);
      at += 2;
      continue;
    }
    size_t length = size - at >= 4 ? (size_t{bytes[at + 2]} << 8) | bytes[at + 3] : 0;
    if (length < 2 || size - at < 2 + length)
      fail("{}: JPEG segment 0x{:02x} at byte {} has length {} with {} bytes left: not a JPEG's structure", name,
           marker, at, length, size - at - 2);
    bool metadata = (marker >= 0xe1 && marker <= 0xed) || marker == 0xef || marker == 0xfe;
    if (!metadata) out.insert(out.end(), bytes + at, bytes + at + 2 + length);
    at += 2 + length;
  }
  out.insert(out.end(), bytes + std::min(at, size), bytes + size);
  return out;
}
}  // namespace

Image decodeImage(const uint8_t* original, size_t originalSize, const std::string& name) {
  const uint8_t* bytes = original;
  size_t size = originalSize;
  const char* extension = sniffImageExtension(bytes, size);
  if (!extension) fail("{}: not a PNG or JPEG image", name);
  if (std::strcmp(extension, ".png") == 0) checkPngStructure(bytes, size, name);
  std::vector<uint8_t> stripped;
  if (std::strcmp(extension, ".jpg") == 0) {
    checkJpegStructure(bytes, size, name);
    stripped = withoutJpegMetadata(bytes, size, name);
    bytes = stripped.data();
    size = stripped.size();
  }
  OIIO::Filesystem::IOMemReader reader(const_cast<uint8_t*>(bytes), size);
  // glTF textures carry straight (unassociated) alpha: keep it so, OIIO would otherwise premultiply.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  OIIO::Filesystem::IOProxy* proxy = &reader;
  config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxy);  // with a config, OIIO 2.4 takes the proxy from it
  // Only the sniffed format's reader, opened here: ImageInput::open would, when that reader refuses the bytes, try
  // every other format on them, and some of those read past the end of a memory buffer (DPX reads 2 KiB headers).
  std::string memoryName = std::string("memory") + extension;
  StderrCapture capture;
  auto input = OIIO::ImageInput::create(memoryName, false, &config, &reader);
  OIIO::ImageSpec opened;
  if (!input || !input->open(memoryName, opened, config)) {
    capture.text();
    fail("{}: cannot decode image: {}", name, oneLine(input ? input->geterror() : OIIO::geterror()));
  }
  const OIIO::ImageSpec spec = input->spec();  // a copy: the reader is closed before the texels are expanded
  if (spec.width <= 0 || spec.height <= 0 || spec.nchannels <= 0 || spec.width > 32768 || spec.height > 32768) {
    capture.text();
    fail("{}: image has unusable size {}x{} with {} channels", name, spec.width, spec.height, spec.nchannels);
  }
  std::vector<uint8_t> raw(static_cast<size_t>(spec.width) * spec.height * spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, raw.data())) {
    capture.text();
    fail("{}: cannot decode image: {}", name, oneLine(input->geterror()));
  }
  input.reset();
  if (std::string said = capture.text(); !said.empty()) log(LogLevel::warning, "{}: {}", name, said);
  Image image;
  image.name = name;
  image.width = spec.width;
  image.height = spec.height;
  image.rgba = expandToRgba(raw.data(), spec.width, spec.height, spec.nchannels);
  return image;
}

namespace {
template <class T>
void writeImage(const std::filesystem::path& path, int width, int height, const T* pixels, OIIO::TypeDesc stored,
                OIIO::TypeDesc given) {
  createParentFolder(path);
  auto output = OIIO::ImageOutput::create(path.string());
  if (!output) fail("{}: cannot write image: {}", path.string(), OIIO::geterror());
  OIIO::ImageSpec spec(width, height, 4, stored);
  spec.attribute("oiio:UnassociatedAlpha", 1);  // our alpha is straight; write it unchanged
  if (!output->open(path.string(), spec) || !output->write_image(given, pixels) || !output->close())
    fail("{}: cannot write image: {}", path.string(), output->geterror());
}

template <class T>
std::vector<T> readImage(const std::filesystem::path& path, OIIO::TypeDesc type, int& width, int& height) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  StderrCapture capture;
  auto input = OIIO::ImageInput::open(path.string(), &config);
  if (!input) {
    capture.text();
    fail("{}: cannot read image: {}", path.string(), oneLine(OIIO::geterror()));
  }
  const OIIO::ImageSpec spec = input->spec();  // a copy: the reader is closed before the texels are expanded
  width = spec.width;
  height = spec.height;
  std::vector<T> raw(static_cast<size_t>(width) * height * spec.nchannels);
  if (!input->read_image(0, 0, 0, spec.nchannels, type, raw.data())) {
    capture.text();
    fail("{}: cannot read image: {}", path.string(), oneLine(input->geterror()));
  }
  input.reset();
  if (std::string said = capture.text(); !said.empty()) log(LogLevel::warning, "{}: {}", path.string(), said);
  if (spec.nchannels == 4) return raw;
  std::vector<T> rgba(static_cast<size_t>(width) * height * 4);
  for (size_t i = 0; i < static_cast<size_t>(width) * height; ++i)
    for (int c = 0; c < 4; ++c)
      rgba[i * 4 + c] = c < spec.nchannels ? raw[i * spec.nchannels + c]
                        : c == 3           ? (std::is_same_v<T, float> ? T(1) : T(255))
                                           : raw[i * spec.nchannels];
  return rgba;
}
}  // namespace

void writeExr(const std::filesystem::path& path, const ImageRGBA32F& image) {
  writeImage(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::HALF, OIIO::TypeDesc::FLOAT);
}

void writePng(const std::filesystem::path& path, const ImageRGBA8& image) {
  writeImage(path, image.width, image.height, image.pixels.data(), OIIO::TypeDesc::UINT8, OIIO::TypeDesc::UINT8);
}

ImageRGBA8 readPng(const std::filesystem::path& path) {
  std::string bytes = readFile(path);  // its chunks checked against its size first, as a texture's are
  const auto* data = reinterpret_cast<const uint8_t*>(bytes.data());
  if (const char* extension = sniffImageExtension(data, bytes.size()); extension && std::strcmp(extension, ".png") == 0)
    checkPngStructure(data, bytes.size(), path.string());
  ImageRGBA8 image;
  image.pixels = readImage<uint8_t>(path, OIIO::TypeDesc::UINT8, image.width, image.height);
  return image;
}

ImageRGBA32F readExr(const std::filesystem::path& path) {
  ImageRGBA32F image;
  image.pixels = readImage<float>(path, OIIO::TypeDesc::FLOAT, image.width, image.height);
  return image;
}

ImageRGBA32F readFloatImage(const std::filesystem::path& path) { return readExr(path); }  // any format OIIO reads

}  // namespace lucent
