# The commit the executable was built from, for `lucent info` and every bench result (cmake/WriteCommit.cmake).
set(LUCENT_COMMIT_CPP ${CMAKE_CURRENT_BINARY_DIR}/commit.cpp)
add_custom_target(lucent_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DOUT=${LUCENT_COMMIT_CPP} -P ${PROJECT_SOURCE_DIR}/cmake/WriteCommit.cmake
  BYPRODUCTS ${LUCENT_COMMIT_CPP}
  COMMENT "Recording the commit")
add_executable(lucent main.cpp cli.cpp cmd_render.cpp cmd_info.cpp cmd_view.cpp cmd_reference.cpp cmd_compare.cpp
                      cmd_bench.cpp sweep.cpp ${LUCENT_COMMIT_CPP})
add_dependencies(lucent lucent_commit)
target_link_libraries(lucent PRIVATE lucent::engine nlohmann_json::nlohmann_json lucent_warnings)
