file(GLOB HEXAGLIDE_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM HEXAGLIDE_CORE_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/no_allocation_test.cpp)
add_executable(core_tests ${HEXAGLIDE_CORE_TESTS})
target_link_libraries(core_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The allocation tests interpose malloc, which the sanitizers' own malloc forbids.
if(NOT HEXAGLIDE_SANITIZE)
  add_executable(no_allocation_tests no_allocation_test.cpp allocation_counter.cpp)
  target_link_libraries(no_allocation_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
  gtest_discover_tests(no_allocation_tests DISCOVERY_TIMEOUT 60)
endif()
