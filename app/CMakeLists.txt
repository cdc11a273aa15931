add_executable(lucent main.cpp cli.cpp cmd_render.cpp cmd_info.cpp cmd_view.cpp cmd_reference.cpp cmd_compare.cpp cmd_bench.cpp)
target_link_libraries(lucent PRIVATE lucent::engine nlohmann_json::nlohmann_json lucent_warnings)
