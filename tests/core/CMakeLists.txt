# Listed one by one: a missing test file stops the configuration instead of leaving it out.
# By the core's rooms (kinematics/, workspace/, certify/, dynamics/, feasibility/, ball/); the helpers they
# share (random and singular poses, smooth motions, the allocation counter) at the top.
add_executable(core_tests
  ball/ball_controller_test.cpp
  ball/ball_simulation_test.cpp
  ball/ball_test.cpp
  calibration/accuracy_test.cpp
  calibration/calibration_test.cpp
  calibration/geometry_parameters_test.cpp
  certify/assembly_modes_test.cpp
  certify/certify_against_scan_test.cpp
  certify/certify_interval_test.cpp
  certify/certify_test.cpp
  certify/examine_box_test.cpp
  dynamics/actuator_sizing_test.cpp
  dynamics/as_built_dynamics_test.cpp
  dynamics/forward_dynamics_test.cpp
  dynamics/inverse_dynamics_test.cpp
  dynamics/mechanism_dynamics_test.cpp
  dynamics/platform_dynamics_test.cpp
  feasibility/retime_per_leg_friction_test.cpp
  identification/excitation_test.cpp
  identification/identification_test.cpp
  identification/regressor_test.cpp
  feasibility/retime_test.cpp
  feasibility/trajectory_check_test.cpp
  kinematics/as_built_kinematics_test.cpp
  kinematics/direct_singularity_test.cpp
  kinematics/forward_kinematics_test.cpp
  kinematics/kinematic_identities_test.cpp
  kinematics/non_finite_input_test.cpp
  kinematics/pose_check_test.cpp
  kinematics/reference_values_test.cpp
  kinematics/robot_parameters_test.cpp
  progress_test.cpp
  workspace/joints_and_clearances_test.cpp
  workspace/singularity_scan_test.cpp
  workspace/workspace_as_built_test.cpp
  workspace/workspace_test.cpp)
target_link_libraries(core_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
hexaglide_precompile(core_tests <Eigen/Dense> <gtest/gtest.h>)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# tests/thesis_values.hpp: the thesis' figures, stated once for every test.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The certifier's interval layer is internal (src/core/certify) and rounds with Boost.Interval.
find_package(Boost 1.74 REQUIRED)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core)
target_link_libraries(core_tests PRIVATE Boost::headers)
# examine_box_test calls the certifier's internal examine_box, with its interval layer.
set_source_files_properties(certify/certify_interval_test.cpp certify/examine_box_test.cpp
                            PROPERTIES COMPILE_OPTIONS -frounding-math SKIP_PRECOMPILE_HEADERS ON)
# direct_singularity_test checks the core's internal LU bounds (src/core/kinematics/lu_bounds.hpp).
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/core/kinematics)
# Under the sanitizers (ten times slower) the longest searches skip themselves: the shorter
# ones run the same code (certify/assembly_modes_test.cpp).
if(HEXAGLIDE_SANITIZE)
  target_compile_definitions(core_tests PRIVATE HEXAGLIDE_TESTS_SANITIZED)
endif()
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)

# The allocation tests interpose malloc, which the sanitizers' own malloc forbids.
if(NOT HEXAGLIDE_SANITIZE)
  add_executable(no_allocation_tests no_allocation_test.cpp allocation_counter.cpp)
  target_link_libraries(no_allocation_tests PRIVATE hexaglide::core GTest::gtest_main hexaglide_warnings)
  target_include_directories(no_allocation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  gtest_discover_tests(no_allocation_tests DISCOVERY_TIMEOUT 60)
endif()
