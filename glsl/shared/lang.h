// Makes the headers in glsl/shared compile as both GLSL and C++. Shared structs use only vec4, uvec4, mat4 and
// 4-byte scalars in groups of four, so std140, std430 and C++ agree on every offset (a vec3 would be 16 bytes in
// std430 and 12 in C++); tests/gpu/layout_test.cpp checks the driver's offsets against offsetof.
#pragma once

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#define LUCENT_BEGIN_SHARED \
  namespace lucent::gpu {   \
  using vec4 = glm::vec4;   \
  using uvec4 = glm::uvec4; \
  using ivec4 = glm::ivec4; \
  using mat4 = glm::mat4;   \
  using uint = std::uint32_t;
#define LUCENT_END_SHARED }
#define LUCENT_STRUCT(name) struct alignas(16) name
#define LUCENT_SIZE_CHECK(name, bytes) static_assert(sizeof(name) == (bytes), #name " layout changed")
#else
#define LUCENT_BEGIN_SHARED
#define LUCENT_END_SHARED
#define LUCENT_STRUCT(name) struct name
#define LUCENT_SIZE_CHECK(name, bytes)
#endif

// Shared functions (shared/brdf.h, shared/lights.h) are written in the common subset of GLSL and C++ with GLM: float
// literals carry an f suffix (GLSL accepts it, and C++ then stays in float), swizzles are spelled as constructors
// (vec3(v) for v.xyz), and LUCENT_FUNCTION makes them inline in C++. LUCENT_BEGIN_SHARED_CODE opens the C++
// namespace with GLSL's vector types and built-ins.
#ifdef __cplusplus
#include <cmath>
#define LUCENT_BEGIN_SHARED_CODE \
  namespace lucent::gpu {        \
  using vec2 = glm::vec2;        \
  using vec3 = glm::vec3;        \
  using vec4 = glm::vec4;        \
  using glm::clamp;              \
  using glm::cross;              \
  using glm::dot;                \
  using glm::length;             \
  using glm::max;                \
  using glm::min;                \
  using glm::mix;                \
  using glm::normalize;          \
  using std::sqrt;               \
  using std::acos;
#define LUCENT_FUNCTION inline
namespace lucent::gpu {
inline constexpr float PI = 3.14159265358979f;
inline float atan(float y, float x) { return std::atan2(y, x); }  // GLSL's two-argument atan
}
#else
#define LUCENT_BEGIN_SHARED_CODE
#define LUCENT_FUNCTION
const float PI = 3.14159265358979;
#endif
