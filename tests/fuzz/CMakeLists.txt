# libFuzzer targets (clang's -fsanitize=fuzzer, with AddressSanitizer and UndefinedBehaviorSanitizer): the preset
# "fuzz" builds them, scripts/test runs each for a few seconds over its corpus, tests/fuzz/run for as long as asked.
# They compile the few engine sources that read untrusted input, not the whole engine (no GL context is needed).
lucent_embed_files(LUCENT_FUZZ_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp ${PROJECT_SOURCE_DIR}
                   ${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf)
add_library(lucent_fuzz_inputs STATIC
  ${PROJECT_SOURCE_DIR}/engine/core/file.cpp
  ${PROJECT_SOURCE_DIR}/engine/core/log.cpp
  ${PROJECT_SOURCE_DIR}/engine/core/stderr_capture.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/animation.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/environment.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/gltf_compression.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/gltf_loader.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/gltf_schema.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/image_io_common.cpp
  ${PROJECT_SOURCE_DIR}/engine/scene/image_io_oiio.cpp
  ${PROJECT_SOURCE_DIR}/engine/render/settings.cpp
  ${PROJECT_SOURCE_DIR}/app/sweep.cpp
  ${LUCENT_FUZZ_EMBEDDED})
target_include_directories(lucent_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR}/engine ${PROJECT_SOURCE_DIR}
                                                     ${PROJECT_SOURCE_DIR}/glsl ${PROJECT_SOURCE_DIR}/app)
target_compile_definitions(lucent_fuzz_inputs PUBLIC GLM_FORCE_XYZW_ONLY)
set(LUCENT_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
target_compile_options(lucent_fuzz_inputs PUBLIC ${LUCENT_FUZZ_FLAGS} -fsanitize=fuzzer-no-link)
target_link_options(lucent_fuzz_inputs PUBLIC -fsanitize=address,undefined)
target_link_libraries(lucent_fuzz_inputs PUBLIC PkgConfig::OIIO TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
                                                fmt::fmt glm::glm PkgConfig::EPOXY meshoptimizer::meshoptimizer lucent_draco)
foreach(target gltf image settings sweep)
  add_executable(lucent_fuzz_${target} ${target}_fuzz.cpp)
  target_link_libraries(lucent_fuzz_${target} PRIVATE lucent_fuzz_inputs)
  target_link_options(lucent_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
