# A controller-like project that uses the installed core through find_package.
cmake_minimum_required(VERSION 3.25)
project(hexaglide_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hexaglide REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hexaglide::core)
