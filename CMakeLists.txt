cmake_minimum_required(VERSION 3.25)
project(hexaglide VERSION 0.1.0 DESCRIPTION "Kinematics and dynamics of the Hexaglide parallel robot" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXAGLIDE_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(HEXAGLIDE_BUILD_TESTS "Build the unit and end-to-end tests" ON)
option(HEXAGLIDE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(HEXAGLIDE_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

# Warnings for the project's own targets only (system headers stay quiet).
add_library(hexaglide_warnings INTERFACE)
target_compile_options(hexaglide_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(HEXAGLIDE_SANITIZE)
  target_compile_options(hexaglide_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  target_link_options(hexaglide_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(HEXAGLIDE_FUZZ)
  # Coverage for libFuzzer and both sanitizers in every target; the harnesses add the fuzzer's
  # main (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_subdirectory(src/core)
add_subdirectory(src/render)
add_subdirectory(src/app)
include(cmake/packaging.cmake)

if(HEXAGLIDE_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(HEXAGLIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
