// Makes the headers in glsl/shared compile as both GLSL and C++. Shared structs use only vec4, uvec4, mat4 and
// 4-byte scalars in groups of four, so std140, std430 and C++ agree on every offset (a vec3 would be 16 bytes in
// std430 and 12 in C++); tests/gpu/layout_test.cpp checks the driver's offsets against offsetof.
#pragma once

#ifdef __cplusplus
#include <cstdint>
#include <glm/glm.hpp>
#define LUCENT_BEGIN_SHARED namespace lucent::gpu { using vec4 = glm::vec4; using uvec4 = glm::uvec4; \
  using ivec4 = glm::ivec4; using mat4 = glm::mat4; using uint = std::uint32_t;
#define LUCENT_END_SHARED }
#define LUCENT_STRUCT(name) struct alignas(16) name
#define LUCENT_SIZE_CHECK(name, bytes) static_assert(sizeof(name) == (bytes), #name " layout changed")
#else
#define LUCENT_BEGIN_SHARED
#define LUCENT_END_SHARED
#define LUCENT_STRUCT(name) struct name
#define LUCENT_SIZE_CHECK(name, bytes)
#endif
