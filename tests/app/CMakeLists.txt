# Listed one by one: a missing test file stops the configuration instead of leaving it out.
add_executable(app_tests
  closest_name_test.cpp
  csv_rows_test.cpp
  exit_status_test.cpp
  interrupt_cleanup_test.cpp
  motion_test.cpp
  option_checks_test.cpp
  output_files_test.cpp
  progress_line_test.cpp
  prompt_test.cpp
  values_test.cpp)
target_link_libraries(app_tests PRIVATE hexaglide::app GTest::gtest_main hexaglide_warnings)
hexaglide_precompile(app_tests <Eigen/Dense> <filesystem> <gtest/gtest.h> <string>)
target_include_directories(app_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(app_tests PRIVATE HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                            HEXAGLIDE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
# End-to-end tests: transcripts piped into the binary.
include(${CMAKE_CURRENT_SOURCE_DIR}/e2e.cmake)
# The batch commands' per-line allocation check interposes malloc, which the sanitizers' own
# malloc forbids (as tests/core/CMakeLists.txt does for the core's check).
if(NOT HEXAGLIDE_SANITIZE)
  add_executable(app_allocation_tests batch_allocation_check.cpp force_profile_allocation_check.cpp
    ${PROJECT_SOURCE_DIR}/tests/core/allocation_counter.cpp)
  target_link_libraries(app_allocation_tests PRIVATE hexaglide::app GTest::gtest_main hexaglide_warnings)
  target_include_directories(app_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(app_allocation_tests DISCOVERY_TIMEOUT 60)
endif()
