# The file formats (src/io), tested on their own: this executable links no part of the program,
# as the Python module does not. Listed one by one: a missing file stops the configuration.
add_executable(io_tests
  csv_test.cpp
  force_table_test.cpp
  report_format_test.cpp
  robot_file_test.cpp
  tolerances_file_test.cpp)
target_link_libraries(io_tests PRIVATE hexaglide::io GTest::gtest_main hexaglide_warnings)
hexaglide_precompile(io_tests <Eigen/Dense> <filesystem> <gtest/gtest.h> <string>)
target_include_directories(io_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(io_tests PRIVATE HEXAGLIDE_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/app/data"
                                           HEXAGLIDE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")
gtest_discover_tests(io_tests DISCOVERY_TIMEOUT 60)
