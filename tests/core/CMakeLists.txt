# Listed one by one: a missing test file stops the configuration instead of leaving it out.
add_executable(core_tests
  direct_singularity_test.cpp
  forward_kinematics_test.cpp
  kinematic_identities_test.cpp
  motion_test.cpp
  pose_check_test.cpp
  reference_values_test.cpp
  robot_parameters_test.cpp)
target_link_libraries(core_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
# direct_singularity_test checks the core's internal LU bounds (src/core/kinematics/lu_bounds.hpp).
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core/kinematics)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The allocation tests interpose malloc, which the sanitizers' own malloc forbids.
if(NOT HEXAGLIDE_SANITIZE)
  add_executable(no_allocation_tests no_allocation_test.cpp allocation_counter.cpp)
  target_link_libraries(no_allocation_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
  gtest_discover_tests(no_allocation_tests DISCOVERY_TIMEOUT 60)
endif()
