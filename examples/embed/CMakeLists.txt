# A program that embeds Lucent through its installed CMake package:
#   cmake --install build/release --prefix /opt/lucent
#   cmake -S examples/embed -B build/embed -DCMAKE_PREFIX_PATH=/opt/lucent && cmake --build build/embed
cmake_minimum_required(VERSION 3.25)
project(lucent_embed LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Lucent 0.1 REQUIRED)
add_executable(lucent_embed main.cpp)
target_link_libraries(lucent_embed PRIVATE Lucent::engine)
