file(GLOB_RECURSE LUCENT_GLSL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/*)
lucent_embed_files(LUCENT_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp ${PROJECT_SOURCE_DIR}
                   ${LUCENT_GLSL_FILES} ${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf)

add_library(lucent_engine STATIC
  core/file.cpp
  core/log.cpp
  core/stderr_capture.cpp
  gl/debug.cpp
  gl/resources.cpp
  gl/timer.cpp
  metrics/image_metrics.cpp
  passes/cone_gbuffer.cpp
  passes/cone_trace.cpp
  passes/cone_upsample.cpp
  passes/depth_prepass.cpp
  passes/forward.cpp
  passes/gbuffer.cpp
  passes/gbuffer_resolve.cpp
  passes/inject.cpp
  passes/light_grid_assign.cpp
  passes/light_grid_cells.cpp
  passes/lighting.cpp
  passes/material_bins.cpp
  passes/registry.cpp
  passes/shadow.cpp
  passes/targets.cpp
  passes/tonemap.cpp
  passes/visibility.cpp
  passes/visibility_raster.cpp
  passes/voxel_bounce.cpp
  passes/voxel_debug.cpp
  passes/voxel_mip.cpp
  passes/voxel_walls.cpp
  passes/voxelize.cpp
  platform/egl_context.cpp
  platform/gl_info.cpp
  platform/window_context.cpp
  shader/preprocessor.cpp
  shader/program.cpp
  scene/gltf_loader.cpp
  scene/gltf_schema.cpp
  scene/image_io_common.cpp
  render/camera.cpp
  render/draw_chunks.cpp
  render/frame_graph.cpp
  render/gpu_scene.cpp
  render/light_grid.cpp
  render/lights.cpp
  render/renderer.cpp
  render/renderer_readback.cpp
  render/settings.cpp
  reference/path_tracer.cpp
  ui/camera_controller.cpp
  ui/performance_panel.cpp
  ui/settings_panel.cpp
  voxel/cone_sets.cpp
  voxel/voxel_volume.cpp
  ${LUCENT_EMBEDDED_CPP})
add_library(lucent::engine ALIAS lucent_engine)

pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_link_libraries(lucent_engine PUBLIC PkgConfig::IMGUI)

# The reference path tracer's ray queries (Debian's libembree-dev ships a CMake config with an imported target).
find_package(embree 3 REQUIRED)
target_link_libraries(lucent_engine PRIVATE embree)

if(LUCENT_IMAGE_IO STREQUAL "oiio")
  target_sources(lucent_engine PRIVATE scene/image_io_oiio.cpp)
  target_link_libraries(lucent_engine PRIVATE PkgConfig::OIIO)
else()
  target_sources(lucent_engine PRIVATE scene/image_io_stb.cpp)
  target_include_directories(lucent_engine SYSTEM PRIVATE ${STB_INCLUDE_DIR})
  target_link_libraries(lucent_engine PRIVATE tinyexr::tinyexr)
endif()

# "glsl/shared/x.h" from C++ and "shared/x.h" from inside glsl/ both resolve.
target_include_directories(lucent_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}
                                                ${PROJECT_SOURCE_DIR}/glsl)
target_link_libraries(lucent_engine PUBLIC PkgConfig::EPOXY PkgConfig::GLFW glm::glm fmt::fmt
                                     PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json lucent_warnings)
target_compile_definitions(lucent_engine PUBLIC GLM_FORCE_XYZW_ONLY)
