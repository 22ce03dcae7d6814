# A controller-like project that uses the installed core through find_package.
# HEADER_CHECKS: a folder of one-line sources, one per installed header (run.cmake writes
# them), each compiled on its own: every public header holds what it needs.
cmake_minimum_required(VERSION 3.25)
project(hexaglide_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hexaglide REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexaglide::core)
file(GLOB header_checks ${HEADER_CHECKS}/*.cpp)
add_library(header_checks OBJECT ${header_checks})
target_link_libraries(header_checks PRIVATE hexaglide::core)
