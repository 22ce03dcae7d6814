# End-to-end tests: run the built `hexaglide` with transcripts piped in and flags given, and
# check what it prints, the files it writes and its exit status (docs/interface.md).
find_package(nlohmann_json 3 REQUIRED)
add_executable(app_e2e_tests
  e2e/accuracy_e2e_test.cpp
  e2e/ball_e2e_test.cpp
  e2e/calibrate_e2e_test.cpp
  e2e/batch_e2e_test.cpp
  e2e/certify_e2e_test.cpp
  e2e/check_e2e_test.cpp
  e2e/commands_e2e_test.cpp
  e2e/dynamics_e2e_test.cpp
  e2e/fk_all_e2e_test.cpp
  e2e/help_e2e_test.cpp
  e2e/identify_e2e_test.cpp
  e2e/interrupt_e2e_test.cpp
  e2e/man_page_e2e_test.cpp
  e2e/menu_e2e_test.cpp
  e2e/pictures_e2e_test.cpp
  e2e/progress_e2e_test.cpp
  e2e/startup_e2e_test.cpp
  e2e/sweep_e2e_test.cpp
  e2e/symmetric_legs_e2e_test.cpp
  e2e/terminal_e2e_test.cpp
  e2e/workspace_e2e_test.cpp)
# The core computes, in the test, what the binary's files must hold (batch ik, fk's errors);
# tests/thesis_values.hpp states the thesis' figures once.
target_include_directories(app_e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(app_e2e_tests PRIVATE hexaglide::core GTest::gtest_main nlohmann_json::nlohmann_json hexaglide_warnings)
hexaglide_precompile(app_e2e_tests <Eigen/Dense> <filesystem> <gtest/gtest.h> <nlohmann/json.hpp> <string>)
target_compile_definitions(app_e2e_tests PRIVATE
  HEXAGLIDE_BINARY="$<TARGET_FILE:hexaglide>"
  HEXAGLIDE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets"
  HEXAGLIDE_PROGRAM_ASSETS_DIR="${PROJECT_BINARY_DIR}/assets"
  HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  HEXAGLIDE_VERSION="${PROJECT_VERSION}"
  HEXAGLIDE_MAN_PAGE="${PROJECT_BINARY_DIR}/hexaglide.1.gz"
  HEXAGLIDE_OSMESA_SONAME="${HEXAGLIDE_OSMESA_SONAME}")
add_dependencies(app_e2e_tests hexaglide hexaglide_man_page)
# Under the sanitizers the tests that only repeat other tests' runs skip themselves
# (symmetric_legs_e2e_test.cpp says why).
if(HEXAGLIDE_SANITIZE)
  target_compile_definitions(app_e2e_tests PRIVATE HEXAGLIDE_TESTS_SANITIZED)
endif()
# The binary renders (draw, fk, video): under HEXAGLIDE_SANITIZE LeakSanitizer ignores Mesa's
# own leaks as in the renderer's tests (tests/render/lsan.supp), nothing else.
gtest_discover_tests(app_e2e_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS e2e
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/render/lsan.supp:print_suppressions=0")
