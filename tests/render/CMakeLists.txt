# Tests of the renderer, on the pictures themselves; plus two dev programs:
# render_demo (writes the pictures to look at) and render_bench (the video pipeline's speed).
find_package(PNG REQUIRED)
add_executable(render_tests render_test.cpp certify_map_test.cpp kept_backdrop_test.cpp)
target_link_libraries(render_tests PRIVATE hexaglide::render GTest::gtest_main PNG::PNG hexaglide_warnings)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Under HEXAGLIDE_SANITIZE, LeakSanitizer ignores Mesa's own leaks (lsan.supp), nothing else.
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# Not under the sanitizers: no test runs them, and scripts/test.sh's sanitizer pass builds only
# what it runs (the Release pass still compiles them).
if(NOT HEXAGLIDE_SANITIZE)
  add_executable(render_demo render_demo.cpp)
  target_link_libraries(render_demo PRIVATE hexaglide::render hexaglide_warnings)

  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE hexaglide::render hexaglide_warnings)
endif()
