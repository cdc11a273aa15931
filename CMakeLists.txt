cmake_minimum_required(VERSION 3.25)
project(lucent VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Image decoding/encoding backend. OpenImageIO is the default; "stb" (stb_image + tinyexr, both Debian
# packages) exists only so the GPU-machine bundle stays under its 64 MiB limit (OIIO pulls ~340 MB of libraries).
set(LUCENT_IMAGE_IO "oiio" CACHE STRING "Image I/O backend: oiio or stb")
set_property(CACHE LUCENT_IMAGE_IO PROPERTY STRINGS oiio stb)
option(LUCENT_BUILD_TESTS "Build the GoogleTest suites" ON)
option(LUCENT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(LUCENT_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
find_package(glm REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)  # std::format is not in GCC 12 (Debian 12)
find_package(meshoptimizer REQUIRED)  # compressed glTF geometry (engine/scene/gltf_compression.h)
if(LUCENT_IMAGE_IO STREQUAL "oiio")
  pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
elseif(LUCENT_IMAGE_IO STREQUAL "stb")
  find_package(tinyexr REQUIRED)
  find_path(STB_INCLUDE_DIR stb/stb_image.h REQUIRED)
else()
  message(FATAL_ERROR "LUCENT_IMAGE_IO must be oiio or stb, not '${LUCENT_IMAGE_IO}'")
endif()

# Flags for Lucent's own code only (third-party headers come in as SYSTEM includes).
add_library(lucent_warnings INTERFACE)
target_compile_options(lucent_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
                                                 -Werror)
if(LUCENT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false maybe-uninitialized warnings inside <regex> and <functional> under -fsanitize at -O2.
  target_compile_options(lucent_warnings INTERFACE -Wno-maybe-uninitialized)
endif()

include(cmake/EmbedFiles.cmake)

add_subdirectory(engine)
add_subdirectory(app)
if(LUCENT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(LUCENT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT LUCENT_IMAGE_IO STREQUAL "oiio")
    message(FATAL_ERROR "LUCENT_FUZZ needs clang (libFuzzer) and the oiio image backend")
  endif()
  add_subdirectory(tests/fuzz)
  add_custom_target(lucent_fuzz DEPENDS lucent_fuzz_gltf lucent_fuzz_image lucent_fuzz_settings lucent_fuzz_sweep)
endif()
