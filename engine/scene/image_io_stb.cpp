// Image I/O through stb_image / stb_image_write (Debian's libstb-dev) and tinyexr (libtinyexr-dev): the build for
// the GPU-machine bundle. Same behaviour as the OpenImageIO backend for the formats Lucent uses.
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_ONLY_HDR
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#pragma GCC diagnostic pop
#include <tinyexr.h>

#include <memory>

#include "core/error.h"
#include "core/file.h"
#include "scene/image_io.h"
#include "scene/image_io_common.h"

namespace lucent {

const char* imageBackendName() { return "stb_image + tinyexr"; }

Image decodeImage(const uint8_t* bytes, size_t size, const std::string& name) {
  const char* extension = sniffImageExtension(bytes, size);
  if (!extension) fail("{}: not a PNG or JPEG image", name);
  if (std::strcmp(extension, ".png") == 0) checkPngStructure(bytes, size, name);
  if (std::strcmp(extension, ".jpg") == 0) checkJpegStructure(bytes, size, name);
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<uint8_t, void (*)(void*)> data(
      stbi_load_from_memory(bytes, static_cast<int>(size), &width, &height, &channels, 4), stbi_image_free);
  if (!data) fail("{}: cannot decode image: {}", name, stbi_failure_reason());
  Image image;
  image.name = name;
  image.width = width;
  image.height = height;
  image.rgba.assign(data.get(), data.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

void writeExr(const std::filesystem::path& path, const ImageRGBA32F& image) {
  createParentFolder(path);
  const char* error = nullptr;
  if (SaveEXR(image.pixels.data(), image.width, image.height, 4, 1, path.c_str(), &error) != TINYEXR_SUCCESS) {
    std::string message = error ? error : "unknown error";
    FreeEXRErrorMessage(error);
    fail("{}: cannot write EXR: {}", path.string(), message);
  }
}

void writePng(const std::filesystem::path& path, const ImageRGBA8& image) {
  createParentFolder(path);
  if (!stbi_write_png(path.c_str(), image.width, image.height, 4, image.pixels.data(), image.width * 4))
    fail("{}: cannot write PNG", path.string());
}

ImageRGBA8 readPng(const std::filesystem::path& path) {
  std::string bytes = readFile(path);  // its chunks checked against its size first, as a texture's are
  const auto* file = reinterpret_cast<const uint8_t*>(bytes.data());
  if (const char* extension = sniffImageExtension(file, bytes.size()); extension && std::strcmp(extension, ".png") == 0)
    checkPngStructure(file, bytes.size(), path.string());
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<uint8_t, void (*)(void*)> data(
      stbi_load_from_memory(file, static_cast<int>(bytes.size()), &width, &height, &channels, 4), stbi_image_free);
  if (!data) fail("{}: cannot read image: {}", path.string(), stbi_failure_reason());
  ImageRGBA8 image{width, height, {}};
  image.pixels.assign(data.get(), data.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

ImageRGBA32F readExr(const std::filesystem::path& path) {
  float* data = nullptr;
  int width = 0, height = 0;
  const char* error = nullptr;
  if (LoadEXR(&data, &width, &height, path.c_str(), &error) != TINYEXR_SUCCESS) {
    std::string message = error ? error : "unknown error";
    FreeEXRErrorMessage(error);
    fail("{}: cannot read EXR: {}", path.string(), message);
  }
  ImageRGBA32F image{width, height, {}};
  image.pixels.assign(data, data + static_cast<size_t>(width) * height * 4);
  free(data);
  return image;
}

ImageRGBA32F readFloatImage(const std::filesystem::path& path) {
  if (path.extension() != ".hdr") return readExr(path);
  std::string bytes = readFile(path);
  int width = 0, height = 0, channels = 0;
  std::unique_ptr<float, void (*)(void*)> data(
      stbi_loadf_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), static_cast<int>(bytes.size()), &width,
                             &height, &channels, 4),
      stbi_image_free);
  if (!data) fail("{}: cannot read image: {}", path.string(), stbi_failure_reason());
  ImageRGBA32F image{width, height, {}};
  image.pixels.assign(data.get(), data.get() + static_cast<size_t>(width) * height * 4);
  return image;
}

}  // namespace lucent
