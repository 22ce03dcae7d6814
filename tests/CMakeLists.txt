find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(core)
add_subdirectory(property)
add_subdirectory(io)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(fuzz)
if(HEXAGLIDE_HAS_PYTHON)
  add_subdirectory(python)
endif()
if(HEXAGLIDE_BUILD_BENCHMARKS AND NOT HEXAGLIDE_SANITIZE)
  add_subdirectory(bench)
endif()
if(NOT HEXAGLIDE_SANITIZE)
  add_test(NAME core_package_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
  # The longest test (a build of its own, 90 s): first of `ctest -j`, so that the run does not
  # end on it alone (its cost in seconds, before CTestCostData.txt has any).
  set_tests_properties(core_package_consumer PROPERTIES COST 90)
endif()
# The installed program on its own (cmake/packaging.cmake): Fig. 5.2 from a scratch prefix.
add_test(NAME installed_program
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install/run.cmake)
