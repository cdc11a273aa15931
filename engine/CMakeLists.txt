file(GLOB_RECURSE LUCENT_GLSL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/*)
lucent_embed_files(LUCENT_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp ${PROJECT_SOURCE_DIR}
                   ${LUCENT_GLSL_FILES} ${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf)

add_library(lucent_engine STATIC
  core/file.cpp
  core/log.cpp
  gl/debug.cpp
  gl/resources.cpp
  gl/timer.cpp
  metrics/image_metrics.cpp
  platform/egl_context.cpp
  platform/gl_info.cpp
  platform/window_context.cpp
  shader/preprocessor.cpp
  shader/program.cpp
  scene/gltf_loader.cpp
  lighting/forward_pass.cpp
  lighting/light_assign_pass.cpp
  lighting/light_grid.cpp
  lighting/light_grid_cells_pass.cpp
  render/camera.cpp
  render/draw_chunks.cpp
  render/gpu_scene.cpp
  render/renderer.cpp
  render/settings.cpp
  render/passes/depth_prepass.cpp
  render/passes/gbuffer_pass.cpp
  render/passes/gbuffer_resolve_pass.cpp
  render/passes/material_bin_pass.cpp
  render/passes/visibility_pass.cpp
  render/passes/visibility_raster_pass.cpp
  render/passes/lighting_pass.cpp
  render/passes/shadow_pass.cpp
  render/passes/tonemap_pass.cpp
  reference/path_tracer.cpp
  ui/camera_controller.cpp
  ui/performance_panel.cpp
  ui/settings_panel.cpp
  voxel/cone_sets.cpp
  voxel/cone_gbuffer_pass.cpp
  voxel/cone_trace_pass.cpp
  voxel/cone_upsample_pass.cpp
  voxel/inject_pass.cpp
  voxel/mip_pass.cpp
  voxel/voxel_debug_pass.cpp
  voxel/voxel_volume.cpp
  voxel/voxelize_pass.cpp
  voxel/wall_pass.cpp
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
