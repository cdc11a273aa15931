add_executable(lucent main.cpp cli.cpp cmd_render.cpp cmd_info.cpp cmd_view.cpp)
target_link_libraries(lucent PRIVATE lucent::engine lucent_warnings)
