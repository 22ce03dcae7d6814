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
option(HEXAGLIDE_PYTHON "Build the Python module (src/python) when pybind11 and NumPy are found" ON)
option(HEXAGLIDE_FUZZ "Build only the libFuzzer harnesses of tests/fuzz (clang; scripts/fuzz.sh)" OFF)

# Warnings for the project's own targets only (system headers stay quiet).
add_library(hexaglide_warnings INTERFACE)
target_compile_options(hexaglide_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 warns falsely inside libstdc++'s std::string concatenation once it is inlined at -O2
# ("forming offset [32, N] is out of the bounds [0, 32]": GCC bugs 105329 and 105651, fixed in
# 13); the warnings name only std::string's own memcpy, never the project's code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12 AND
   CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hexaglide_warnings INTERFACE -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
endif()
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

# Precompiled headers: Eigen, the standard library and GoogleTest are parsed once per target
# instead of once per file (a third of a test file's compile time; scripts/test.sh builds
# everything twice). hexaglide_precompile(TARGET HEADER...) names what TARGET's files share.
option(HEXAGLIDE_PRECOMPILED_HEADERS "Precompile the headers the project's targets share" ON)
function(hexaglide_precompile target)
  if(HEXAGLIDE_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE ${ARGN})
  endif()
endfunction()

# Unity builds: each target's sources compiled in batches of 8, so that the headers they share
# (Eigen, CLI11, nlohmann-json, GoogleTest) are parsed and instantiated once per batch: a third
# less time for a whole build, which scripts/test.sh makes twice (README "Tests"). Sources with
# options of their own (the certifier's -frounding-math) stay on their own. For a developer's
# incremental builds, -DCMAKE_UNITY_BUILD=OFF recompiles one file instead of its batch.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_subdirectory(src/core)
add_subdirectory(src/render)
add_subdirectory(src/io)
add_subdirectory(src/app)
# Not under the sanitizers: the interpreter that loads the module is not instrumented.
if(HEXAGLIDE_PYTHON AND NOT HEXAGLIDE_SANITIZE AND NOT HEXAGLIDE_FUZZ)
  add_subdirectory(src/python)
endif()
include(cmake/packaging.cmake)

if(HEXAGLIDE_FUZZ)
  add_subdirectory(tests/fuzz)
elseif(HEXAGLIDE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
