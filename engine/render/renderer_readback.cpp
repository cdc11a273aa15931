// The renderer's read-backs of the frame's targets (images, depth, visibility, materials, raster counters): for the
// CLI, the tests and the metrics; the scheduling is in renderer.cpp.
#include <algorithm>

#include "glsl/shared/bindings.h"
#include "passes/targets.h"
#include "render/renderer.h"

namespace lucent {

namespace {
// GL's row 0 is the bottom; images here start at the top.
template <class T>
void flipRows(const std::vector<T>& raw, std::vector<T>& out, int width, int height) {
  out.resize(raw.size());
  size_t row = static_cast<size_t>(width) * 4;
  for (int y = 0; y < height; ++y)
    std::copy_n(&raw[static_cast<size_t>(height - 1 - y) * row], row, &out[static_cast<size_t>(y) * row]);
}
}  // namespace

ImageRGBA32F Renderer::readHdr() const {
  ImageRGBA32F image{width_, height_, {}};
  std::vector<float> raw(static_cast<size_t>(width_) * height_ * 4);
  glGetTextureImage(graph_.resources().texture(Res::hdr).get(), 0, GL_RGBA, GL_FLOAT,
                    static_cast<GLsizei>(raw.size() * sizeof(float)), raw.data());
  flipRows(raw, image.pixels, width_, height_);
  return image;
}

ImageRGBA8 Renderer::readLdr() const {
  ImageRGBA8 image{width_, height_, {}};
  std::vector<uint8_t> raw(static_cast<size_t>(width_) * height_ * 4);
  glGetTextureImage(graph_.resources().texture(Res::ldr).get(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                    static_cast<GLsizei>(raw.size()), raw.data());
  flipRows(raw, image.pixels, width_, height_);
  return image;
}

std::vector<float> Renderer::readDepth() const {
  const FrameResources& r = graph_.resources();
  if (!r.has(Res::depth)) return {};  // forward shading with MSAA keeps only multisampled depth
  const gl::Texture& depth = r.texture(Res::depth);
  std::vector<float> out(static_cast<size_t>(width_) * static_cast<size_t>(height_));
  glGetTextureImage(depth.get(), 0, depth.desc().format == GL_R32F ? GL_RED : GL_DEPTH_COMPONENT, GL_FLOAT,
                    static_cast<GLsizei>(out.size() * 4), out.data());
  return out;
}

std::vector<uint32_t> Renderer::readVisibility() const {
  const FrameResources& r = graph_.resources();
  if (!r.has(Res::visibility)) return {};
  const gl::Texture& visibility = r.texture(Res::visibility);
  size_t pixels = static_cast<size_t>(width_) * static_cast<size_t>(height_);
  bool packed = visibility.desc().format == GL_R32UI;
  std::vector<uint32_t> words(pixels * (packed ? 1 : 2));
  glGetTextureImage(visibility.get(), 0, packed ? GL_RED_INTEGER : GL_RG_INTEGER, GL_UNSIGNED_INT,
                    static_cast<GLsizei>(words.size() * 4), words.data());
  if (packed) return words;
  std::vector<uint32_t> first(pixels);
  for (size_t p = 0; p < pixels; ++p) first[p] = words[2 * p];
  return first;
}

std::vector<int> Renderer::readMaterials() const {
  std::vector<uint32_t> words = readVisibility();
  if (words.empty()) return {};
  std::vector<int> materials(words.size(), -1);
  // The visibility buffer holds the draw's index in the draws buffer; draws() is sorted by material.
  std::vector<int> materialOfDraw(gpuScene_.draws().size(), -1);
  for (const DrawItem& d : gpuScene_.draws()) materialOfDraw[d.drawIndex] = d.material;
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      uint32_t word = words[static_cast<size_t>(height_ - 1 - y) * static_cast<size_t>(width_) + x];
      uint32_t draw = primitiveBits_ > 0 ? word >> primitiveBits_ : word;  // draw index + 1; 0: nothing drawn
      if (draw == 0 || draw > materialOfDraw.size()) continue;
      materials[static_cast<size_t>(y) * static_cast<size_t>(width_) + x] = materialOfDraw[draw - 1];
    }
  return materials;
}

glm::uvec4 Renderer::rasterCounts() const {
  glm::uvec4 sum(0);
  const FrameResources& r = graph_.resources();
  if (!r.has(Res::rasterCounters)) return sum;
  const gl::Buffer& buffer = r.buffer(Res::rasterCounters);
  std::vector<gpu::RasterCounters> counters(buffer.bytes() / sizeof(gpu::RasterCounters));
  glGetNamedBufferSubData(buffer.get(), 0, static_cast<GLsizeiptr>(buffer.bytes()), counters.data());
  for (const gpu::RasterCounters& c : counters) sum += c.counts;
  return sum;
}

}  // namespace lucent
