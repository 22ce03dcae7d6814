file(GLOB HEXAGLIDE_APP_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(HEXAGLIDE_APP_TESTS)
  add_executable(app_tests ${HEXAGLIDE_APP_TESTS})
  target_link_libraries(app_tests PRIVATE hexaglide::app GTest::gtest_main hexaglide_warnings)
  target_compile_definitions(app_tests PRIVATE HEXAGLIDE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
endif()
# End-to-end tests (transcripts piped into the binary) are added by e2e.cmake when present.
include(${CMAKE_CURRENT_SOURCE_DIR}/e2e.cmake OPTIONAL)
