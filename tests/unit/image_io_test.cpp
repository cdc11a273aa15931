#include "scene/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "core/file.h"

namespace lucent {
namespace {

std::filesystem::path outputDir() {
  std::filesystem::path dir = std::filesystem::path(LUCENT_TEST_OUTPUT_DIR) / "image_io";
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(ImageIo, PngRoundTripIsExact) {
  ImageRGBA8 image{7, 3, {}};
  for (int i = 0; i < 7 * 3 * 4; ++i) image.pixels.push_back(static_cast<uint8_t>(i * 37 % 256));
  auto path = outputDir() / "roundtrip.png";
  writePng(path, image);
  ImageRGBA8 back = readPng(path);
  EXPECT_EQ(back.width, 7);
  EXPECT_EQ(back.height, 3);
  EXPECT_EQ(back.pixels, image.pixels);
  // And through the in-memory decoder the glTF importer uses.
  std::string bytes = readFile(path);
  Image decoded = decodeImage(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(), "roundtrip.png");
  EXPECT_EQ(decoded.rgba, image.pixels);
}

TEST(ImageIo, ExrRoundTripWithinHalfPrecision) {
  ImageRGBA32F image{4, 2, {}};
  for (int i = 0; i < 4 * 2 * 4; ++i) image.pixels.push_back(0.001f * static_cast<float>(i * i * i) + 0.25f);
  auto path = outputDir() / "roundtrip.exr";
  writeExr(path, image);
  ImageRGBA32F back = readExr(path);
  ASSERT_EQ(back.pixels.size(), image.pixels.size());
  // EXR stores half floats: 11 significant bits, relative error at most 2^-11.
  for (size_t i = 0; i < image.pixels.size(); ++i)
    EXPECT_NEAR(back.pixels[i], image.pixels[i], image.pixels[i] * (1.0f / 2048.0f)) << i;
}

TEST(ImageIo, GarbageIsAnErrorNamingTheImage) {
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  try {
    decodeImage(garbage, sizeof(garbage), "scene.gltf: image 3");
    FAIL();
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("scene.gltf: image 3: not a PNG or JPEG"), std::string::npos);
  }
  const uint8_t truncatedPng[] = {0x89, 'P', 'N', 'G', 0x0d, 0x0a, 0x1a, 0x0a, 0, 0, 0};
  EXPECT_THROW(decodeImage(truncatedPng, sizeof(truncatedPng), "t.png"), Error);
}

}  // namespace
}  // namespace lucent
