# Property tests (RapidCheck, Debian librapidcheck-dev): the project's strongest claims ("proven
# complete", "certified", "time-optimal", "feasible") checked on generated inputs against oracles
# written here, independently of the code under test. Each test's seed is fixed (RC_PARAMS below)
# and printed by RapidCheck when a case fails, with the shrunk counterexample; shrinking is on.
# Listed one by one, as in tests/core.
find_package(rapidcheck REQUIRED)
add_executable(property_tests
  certify_property_test.cpp
  check_property_test.cpp
  dynamics_property_test.cpp
  fk_all_property_test.cpp
  property_main.cpp
  retime_property_test.cpp)
target_link_libraries(property_tests PRIVATE hexaglide::core rapidcheck rapidcheck_gtest GTest::gtest hexaglide_warnings)
target_include_directories(property_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
hexaglide_precompile(property_tests <Eigen/Dense> <gtest/gtest.h> <rapidcheck.h>)
if(HEXAGLIDE_SANITIZE)
  target_compile_definitions(property_tests PRIVATE HEXAGLIDE_TESTS_SANITIZED)
endif()
# A fixed seed for every run (CI and by hand alike); RC_PARAMS="seed=N" on the command line
# replays another. verbose_progress off: a failing case prints its seed and counterexample.
set(HEXAGLIDE_PROPERTY_SEED 20261224)
gtest_discover_tests(property_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "RC_PARAMS=seed=${HEXAGLIDE_PROPERTY_SEED}")
