file(GLOB HEXAGLIDE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(core_tests ${HEXAGLIDE_CORE_TESTS})
target_link_libraries(core_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
