// RAII GL resources over direct state access: immutable storage, a debug label on every object, and a byte count
// per object so the renderer can report GPU memory per resource. Nothing is bound to be edited.
#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gl/handle.h"

namespace lucent::gl {

namespace detail {
inline void deleteBuffer(GLuint n) { glDeleteBuffers(1, &n); }
inline void deleteTexture(GLuint n) { glDeleteTextures(1, &n); }
inline void deleteSampler(GLuint n) { glDeleteSamplers(1, &n); }
inline void deleteFramebuffer(GLuint n) { glDeleteFramebuffers(1, &n); }
inline void deleteVertexArray(GLuint n) { glDeleteVertexArrays(1, &n); }
inline void deleteQuery(GLuint n) { glDeleteQueries(1, &n); }
inline void deleteProgram(GLuint n) { glDeleteProgram(n); }
}  // namespace detail

// Bytes of GPU memory held by live Buffer and Texture objects (what Lucent allocated, not driver overhead).
int64_t allocatedBytes();

class Buffer {
 public:
  Buffer() = default;
  // flags: glNamedBufferStorage flags (GL_DYNAMIC_STORAGE_BIT for buffers updated with update()).
  Buffer(std::string_view label, size_t bytes, const void* data = nullptr, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
  Buffer(Buffer&& other) noexcept;
  Buffer& operator=(Buffer&& other) noexcept;
  ~Buffer();

  void update(const void* data, size_t bytes, size_t offset = 0);
  GLuint get() const { return handle_.get(); }
  size_t bytes() const { return bytes_; }
  explicit operator bool() const { return bool(handle_); }

 private:
  Handle<detail::deleteBuffer> handle_;
  size_t bytes_ = 0;
};

struct TextureDesc {
  GLenum target = GL_TEXTURE_2D;         // GL_TEXTURE_2D, GL_TEXTURE_2D_ARRAY, GL_TEXTURE_3D
  GLenum format = GL_RGBA8;              // sized internal format
  int width = 1, height = 1, depth = 1;  // depth: layers for arrays, slices for 3D
  int levels = 1;
  int samples = 1;  // GL_TEXTURE_2D_MULTISAMPLE only: samples per pixel (fixed sample locations)
};

int mipLevelCount(int width, int height, int depth = 1);
size_t bytesPerTexel(GLenum format);
size_t storageBytes(const TextureDesc& desc);  // every level and sample
// GL_MAX_SHADER_STORAGE_BLOCK_SIZE: past it the GL promises nothing of what a shader reads or writes in one binding
// (llvmpipe: 128 MiB; NVIDIA: 2 GiB). Every buffer Lucent binds, it binds whole as a shader storage block.
uint64_t storageBlockLimit();

class Texture {
 public:
  Texture() = default;
  Texture(std::string_view label, const TextureDesc& desc);
  // A view of `source`'s storage (level 0, all layers) in another format of its class (e.g. RGBA8 over
  // SRGB8_ALPHA8, for image stores); owns no memory of its own (bytes() is 0).
  static Texture view(std::string_view label, const Texture& source, GLenum format);
  Texture(Texture&& other) noexcept;
  Texture& operator=(Texture&& other) noexcept;
  ~Texture();

  GLuint get() const { return handle_.get(); }
  const TextureDesc& desc() const { return desc_; }
  size_t bytes() const { return bytes_; }
  explicit operator bool() const { return bool(handle_); }

 private:
  Handle<detail::deleteTexture> handle_;
  TextureDesc desc_;
  size_t bytes_ = 0;
};

class Sampler {
 public:
  Sampler() = default;
  explicit Sampler(std::string_view label);
  GLuint get() const { return handle_.get(); }
  void set(GLenum parameter, GLint value) { glSamplerParameteri(handle_.get(), parameter, value); }
  void setFloat(GLenum parameter, GLfloat value) { glSamplerParameterf(handle_.get(), parameter, value); }

 private:
  Handle<detail::deleteSampler> handle_;
};

class Framebuffer {
 public:
  Framebuffer() = default;
  explicit Framebuffer(std::string_view label);
  GLuint get() const { return handle_.get(); }
  void attach(GLenum attachment, const Texture& texture, int level = 0);
  void attachLayer(GLenum attachment, const Texture& texture, int layer, int level = 0);
  void setDrawBuffers(int colorCount);
  void checkComplete(std::string_view label) const;

 private:
  Handle<detail::deleteFramebuffer> handle_;
};

class VertexArray {
 public:
  VertexArray() = default;
  explicit VertexArray(std::string_view label);
  GLuint get() const { return handle_.get(); }

 private:
  Handle<detail::deleteVertexArray> handle_;
};

}  // namespace lucent::gl
