find_package(GTest REQUIRED)
include(GoogleTest)

# LUCENT_COMMAND: the lucent executable as tests run it in a shell, a child process, with LeakSanitizer's check at
# exit off, as the asan test preset has it for the test processes too (CMakePresets.json): its stop-the-world tracer
# crashes (signal 11 in the tracer) at the exit of processes whose llvmpipe threads are winding down, a test process
# or a `lucent render` child, in two CI runs of three. AddressSanitizer and UBSan stay on everywhere.
set(LUCENT_TEST_DEFINITIONS LUCENT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" LUCENT_EXECUTABLE="$<TARGET_FILE:lucent>"
                            LUCENT_COMMAND="ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:lucent>"
                            LUCENT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")

# Unit tests: no GL context.
add_executable(lucent_unit_tests
  unit/camera_controller_test.cpp
  unit/brdf_albedo_test.cpp
  unit/camera_test.cpp
  unit/draw_chunks_test.cpp
  unit/voxel_bricks_test.cpp
  unit/geometry_test.cpp
  unit/animation_test.cpp
  unit/compose_test.cpp
  unit/gltf_compression_test.cpp
  unit/gltf_import_test.cpp
  unit/hostile_input_test.cpp
  unit/bad_input_test.cpp
  unit/image_io_test.cpp
  unit/stderr_capture_test.cpp
  unit/metrics_test.cpp
  unit/preprocessor_test.cpp
  unit/reference_test.cpp
  unit/settings_test.cpp
  unit/test_files.cpp)
# The compression tests write files with meshoptimizer's encoders and Draco's (in a library of its own, as the
# engine's decoder is: engine/draco/draco_mesh.h).
add_library(lucent_test_draco_encoder SHARED draco/draco_encoder.cpp)
target_link_libraries(lucent_test_draco_encoder PRIVATE draco::draco_static lucent_warnings)
set_target_properties(lucent_test_draco_encoder PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(lucent_test_draco_encoder PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(lucent_unit_tests PRIVATE lucent::engine GTest::gtest_main nlohmann_json::nlohmann_json
                                                lucent_warnings meshoptimizer::meshoptimizer lucent_test_draco_encoder)
target_include_directories(lucent_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/draco)
target_compile_definitions(lucent_unit_tests PRIVATE ${LUCENT_TEST_DEFINITIONS})
add_dependencies(lucent_unit_tests lucent)  # the CLI tests run the real executable
gtest_discover_tests(lucent_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# GPU tests: a real OpenGL 4.5 core context through EGL (llvmpipe on CI). Any GL error fails the test.
add_executable(lucent_gpu_tests
  gpu/gpu_test.cpp
  gpu/accuracy_test.cpp
  gpu/layout_test.cpp
  gpu/shader_test.cpp
  gpu/lighting_test.cpp
  gpu/golden_test.cpp
  gpu/voxel_test.cpp
  gpu/voxel_bricks_test.cpp
  gpu/animation_test.cpp
  gpu/render_cli_test.cpp
  gpu/viewer_test.cpp
  gpu/light_culling_test.cpp
  gpu/forward_test.cpp
  gpu/frame_graph_test.cpp
  gpu/visibility_test.cpp
  gpu/bench_test.cpp)
target_link_libraries(lucent_gpu_tests PRIVATE lucent::engine GTest::gtest_main lucent_warnings)
target_compile_definitions(lucent_gpu_tests PRIVATE ${LUCENT_TEST_DEFINITIONS})
add_dependencies(lucent_gpu_tests lucent)
gtest_discover_tests(lucent_gpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gpu)
