#include "gl/resources.h"

#include <algorithm>
#include <atomic>
#include <bit>

#include "core/error.h"
#include "gl/debug.h"

namespace lucent::gl {
namespace {
std::atomic<int64_t> liveBytes{0};
}

int64_t allocatedBytes() { return liveBytes.load(); }

Buffer::Buffer(std::string_view label, size_t bytes, const void* data, GLbitfield flags) : bytes_(bytes) {
  LUCENT_ASSERT(bytes > 0);
  GLuint name = 0;
  glCreateBuffers(1, &name);
  handle_ = Handle<detail::deleteBuffer>(name);
  glNamedBufferStorage(name, static_cast<GLsizeiptr>(bytes), data, flags);
  labelObject(GL_BUFFER, name, label);
  liveBytes += static_cast<int64_t>(bytes_);
}

Buffer::Buffer(Buffer&& other) noexcept : handle_(std::move(other.handle_)), bytes_(std::exchange(other.bytes_, 0)) {}

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    liveBytes -= static_cast<int64_t>(bytes_);
    handle_ = std::move(other.handle_);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

Buffer::~Buffer() { liveBytes -= static_cast<int64_t>(bytes_); }

void Buffer::update(const void* data, size_t bytes, size_t offset) {
  LUCENT_ASSERT(offset + bytes <= bytes_);
  glNamedBufferSubData(handle_.get(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

int mipLevelCount(int width, int height, int depth) {
  int largest = std::max({width, height, depth, 1});
  return std::bit_width(static_cast<unsigned>(largest));
}

size_t bytesPerTexel(GLenum format) {
  switch (format) {
    case GL_R8:
      return 1;
    case GL_RG8:
    case GL_R16F:
    case GL_DEPTH_COMPONENT16:
      return 2;
    case GL_RGBA8:
    case GL_SRGB8_ALPHA8:
    case GL_R32F:
    case GL_R32UI:
    case GL_RG16F:
    case GL_RG16:
    case GL_RGB10_A2:
    case GL_R11F_G11F_B10F:
    case GL_DEPTH_COMPONENT24:
    case GL_DEPTH_COMPONENT32F:
      return 4;
    case GL_RGBA16:
    case GL_RGBA16F:
    case GL_RG32F:
    case GL_RG32UI:
      return 8;
    case GL_RGBA32F:
      return 16;
    default:
      LUCENT_ASSERT(false && "bytesPerTexel: add this format");
      return 0;
  }
}

Texture::Texture(std::string_view label, const TextureDesc& desc) : desc_(desc) {
  GLuint name = 0;
  glCreateTextures(desc.target, 1, &name);
  handle_ = Handle<detail::deleteTexture>(name);
  if (desc.target == GL_TEXTURE_2D)
    glTextureStorage2D(name, desc.levels, desc.format, desc.width, desc.height);
  else if (desc.target == GL_TEXTURE_2D_MULTISAMPLE)
    glTextureStorage2DMultisample(name, desc.samples, desc.format, desc.width, desc.height, GL_TRUE);
  else
    glTextureStorage3D(name, desc.levels, desc.format, desc.width, desc.height, desc.depth);
  labelObject(GL_TEXTURE, name, label);
  bytes_ = storageBytes(desc);
  liveBytes += static_cast<int64_t>(bytes_);
}

uint64_t storageBlockLimit() {
  GLint64 limit = 0;
  glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &limit);
  return limit > 0 ? static_cast<uint64_t>(limit) : UINT64_MAX;
}

size_t storageBytes(const TextureDesc& desc) {
  size_t texelBytes = bytesPerTexel(desc.format), bytes = 0;
  for (int level = 0; level < desc.levels; ++level) {
    size_t w = static_cast<size_t>(std::max(desc.width >> level, 1));
    size_t h = static_cast<size_t>(std::max(desc.height >> level, 1));
    size_t d = desc.target == GL_TEXTURE_3D ? static_cast<size_t>(std::max(desc.depth >> level, 1))
                                            : static_cast<size_t>(desc.depth);
    bytes += w * h * d * texelBytes * static_cast<size_t>(std::max(desc.samples, 1));
  }
  return bytes;
}

Texture Texture::view(std::string_view label, const Texture& source, GLenum format) {
  Texture view;
  GLuint name = 0;
  glGenTextures(1, &name);  // glTextureView needs a name that has never been bound
  glTextureView(name, source.desc_.target, source.get(), format, 0, 1, 0, 1);
  view.handle_ = Handle<detail::deleteTexture>(name);
  view.desc_ = source.desc_;
  view.desc_.format = format;
  view.desc_.levels = 1;
  labelObject(GL_TEXTURE, name, label);
  return view;
}

Texture::Texture(Texture&& other) noexcept
    : handle_(std::move(other.handle_)), desc_(other.desc_), bytes_(std::exchange(other.bytes_, 0)) {}

Texture& Texture::operator=(Texture&& other) noexcept {
  if (this != &other) {
    liveBytes -= static_cast<int64_t>(bytes_);
    handle_ = std::move(other.handle_);
    desc_ = other.desc_;
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

Texture::~Texture() { liveBytes -= static_cast<int64_t>(bytes_); }

Sampler::Sampler(std::string_view label) {
  GLuint name = 0;
  glCreateSamplers(1, &name);
  handle_ = Handle<detail::deleteSampler>(name);
  labelObject(GL_SAMPLER, name, label);
}

Framebuffer::Framebuffer(std::string_view label) {
  GLuint name = 0;
  glCreateFramebuffers(1, &name);
  handle_ = Handle<detail::deleteFramebuffer>(name);
  labelObject(GL_FRAMEBUFFER, name, label);
}

void Framebuffer::attach(GLenum attachment, const Texture& texture, int level) {
  glNamedFramebufferTexture(handle_.get(), attachment, texture.get(), level);
}

void Framebuffer::attachLayer(GLenum attachment, const Texture& texture, int layer, int level) {
  glNamedFramebufferTextureLayer(handle_.get(), attachment, texture.get(), level, layer);
}

void Framebuffer::setDrawBuffers(int colorCount) {
  GLenum buffers[8];
  LUCENT_ASSERT(colorCount <= 8);
  for (int i = 0; i < colorCount; ++i) buffers[i] = GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i);
  if (colorCount == 0)
    glNamedFramebufferDrawBuffer(handle_.get(), GL_NONE);
  else
    glNamedFramebufferDrawBuffers(handle_.get(), colorCount, buffers);
}

void Framebuffer::checkComplete(std::string_view label) const {
  GLenum status = glCheckNamedFramebufferStatus(handle_.get(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) fail("framebuffer {} is incomplete (0x{:04x})", label, status);
}

VertexArray::VertexArray(std::string_view label) {
  GLuint name = 0;
  glCreateVertexArrays(1, &name);
  handle_ = Handle<detail::deleteVertexArray>(name);
  labelObject(GL_VERTEX_ARRAY, name, label);
}

}  // namespace lucent::gl
