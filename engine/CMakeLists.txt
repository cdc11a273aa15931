file(GLOB_RECURSE LUCENT_GLSL_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/glsl/*)
lucent_embed_files(LUCENT_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp ${PROJECT_SOURCE_DIR}
                   ${LUCENT_GLSL_FILES} ${PROJECT_SOURCE_DIR}/assets/cornell_box.gltf)

add_library(lucent_engine STATIC
  api/lucent.cpp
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
  scene/environment.cpp
  scene/animation.cpp
  scene/compose.cpp
  scene/gltf_compression.cpp
  scene/gltf_loader.cpp
  scene/gltf_schema.cpp
  scene/image_io_common.cpp
  render/animation_player.cpp
  render/brdf_albedo.cpp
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
  voxel/bricks.cpp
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
# Installed, the public headers keep these paths under include/lucent (below).
target_include_directories(lucent_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/glsl> $<INSTALL_INTERFACE:include> $<INSTALL_INTERFACE:include/lucent>
  $<INSTALL_INTERFACE:include/lucent/glsl>)
target_link_libraries(lucent_engine PUBLIC PkgConfig::EPOXY PkgConfig::GLFW glm::glm fmt::fmt
                                     PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json lucent_warnings)
# Compressed glTF geometry (EXT_meshopt_compression, KHR_draco_mesh_compression: scene/gltf_compression.h). Draco's
# decoder lives in a shared library of its own, lucent_draco (draco/draco_mesh.h says why): Draco's archive linked in
# with its symbols hidden (hidden visibility, --exclude-libs), only decodeDracoMesh exported.
add_library(lucent_draco SHARED draco/draco_mesh.cpp)
target_include_directories(lucent_draco PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lucent_draco PRIVATE draco::draco_static lucent_warnings)
set_target_properties(lucent_draco PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_options(lucent_draco PRIVATE -Wl,--exclude-libs,ALL)
target_link_libraries(lucent_engine PRIVATE meshoptimizer::meshoptimizer lucent_draco)
target_compile_definitions(lucent_engine PUBLIC GLM_FORCE_XYZW_ONLY)
if(LUCENT_SANITIZE)  # a program linking the sanitized library links the sanitizers' runtimes too
  target_link_options(lucent_engine INTERFACE -fsanitize=address,undefined)
endif()

# `cmake --install`: the engine library, the public headers (api/lucent.h as <lucent/lucent.h> and the few it
# includes: context, scene, glTF loading, camera, settings, image I/O, errors), the shaders (embedded in the library;
# LUCENT_GLSL_DIR may point at the copy) and a CMake package: find_package(Lucent) gives Lucent::engine
# (examples/embed).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set_target_properties(lucent_engine PROPERTIES EXPORT_NAME engine)
install(TARGETS lucent_engine lucent_warnings lucent_draco EXPORT LucentTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES api/lucent.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lucent)
foreach(header core/error.h platform/gl_context.h render/camera.h render/settings.h scene/scene.h
               scene/gltf_loader.h scene/image_io.h)
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lucent/${folder})
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/glsl/shared/types.h ${PROJECT_SOURCE_DIR}/glsl/shared/lang.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/lucent/glsl/shared)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/glsl/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lucent/glsl)
install(EXPORT LucentTargets NAMESPACE Lucent:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lucent)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/LucentConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/LucentConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lucent)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/LucentConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/LucentConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/LucentConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Lucent)
