# The core: robot model, kinematics, dynamics. No I/O, no terminal, no pictures.
# Listed one by one: a missing file stops the configuration instead of leaving it out.
add_library(hexaglide_core STATIC
  model/robot.cpp
  calibration/geometry_parameters.cpp
  calibration/accuracy.cpp
  calibration/identification_model.cpp
  calibration/identifiability.cpp
  calibration/calibration.cpp
  calibration/calibration_plan.cpp
  kinematics/pose.cpp
  kinematics/inverse_kinematics.cpp
  kinematics/jacobian.cpp
  kinematics/lu_bounds.cpp
  kinematics/forward_kinematics.cpp
  workspace/pose_check.cpp
  workspace/joint_angles.cpp
  workspace/clearances.cpp
  workspace/column_interval.cpp
  workspace/workspace.cpp
  workspace/planar_region.cpp
  workspace/workspace_boundary.cpp
  workspace/singularity_scan.cpp
  certify/assembly_modes.cpp
  certify/box_model.cpp
  certify/certify.cpp
  certify/determinant.cpp
  certify/examine.cpp
  certify/find_limit.cpp
  certify/interval.cpp
  certify/pose_box.cpp
  certify/singular_segment.cpp
  certify/witness.cpp
  dynamics/platform_dynamics.cpp
  dynamics/forward_dynamics.cpp
  dynamics/inverse_dynamics.cpp
  dynamics/mechanism_dynamics.cpp
  dynamics/drive.cpp
  dynamics/actuator_sizing.cpp
  feasibility/limits.cpp
  feasibility/retime.cpp
  feasibility/retime_path.cpp
  feasibility/speed_bounds.cpp
  feasibility/trajectory_check.cpp
  ball/ball.cpp
  ball/camera.cpp
  ball/controller.cpp
  ball/estimator.cpp
  ball/figures.cpp
  ball/lqr.cpp
  ball/path.cpp
  ball/platform_motion.cpp
  ball/reference_blend.cpp
  ball/simulation.cpp
  identification/dynamic_parameters.cpp
  identification/regressor.cpp
  identification/log_motion.cpp
  identification/identification.cpp
  identification/excitation.cpp
  identification/log_simulation.cpp)
add_library(hexaglide::core ALIAS hexaglide_core)
# The certifier: Boost.Interval (headers only, not in the public headers) rounds
# outward; -frounding-math keeps the compiler from folding or moving floating-point operations
# across the changes of rounding mode. Worker threads: Threads.
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
set(HEXAGLIDE_CERTIFY_SOURCES certify/assembly_modes.cpp certify/box_model.cpp certify/certify.cpp certify/determinant.cpp certify/examine.cpp
    certify/find_limit.cpp certify/interval.cpp certify/pose_box.cpp certify/singular_segment.cpp
    certify/witness.cpp)
set_source_files_properties(${HEXAGLIDE_CERTIFY_SOURCES} PROPERTIES COMPILE_OPTIONS -frounding-math)
# (and so without the precompiled headers, which are made without it)
set_source_files_properties(${HEXAGLIDE_CERTIFY_SOURCES} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
hexaglide_precompile(hexaglide_core <Eigen/Dense> <vector>)
target_include_directories(hexaglide_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexaglide_core PRIVATE $<BUILD_INTERFACE:Boost::headers> PUBLIC Threads::Threads)
# Calibration's Levenberg-Marquardt (calibration/calibration.cpp alone includes it; it is in no
# public header). Ceres (Debian libceres-dev) pulls SuiteSparse, glog and gflags in.
find_package(Ceres REQUIRED)
target_link_libraries(hexaglide_core PRIVATE Ceres::ceres)
# (and outside the unity batches: glog's CHECK and LOG macros stay out of the other files)
set_source_files_properties(calibration/calibration.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(hexaglide_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(hexaglide_core PUBLIC Eigen3::Eigen PRIVATE $<BUILD_INTERFACE:hexaglide_warnings>)
set_target_properties(hexaglide_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME core)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
# The `development` component (cmake/packaging.cmake: the package hexaglide-dev).
install(TARGETS hexaglide_core EXPORT hexaglideTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hexaglide DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development
  PATTERN render EXCLUDE)
install(EXPORT hexaglideTargets NAMESPACE hexaglide:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexaglide
  COMPONENT development)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfig.cmake
  "include(CMakeFindDependencyMacro)\nfind_dependency(Eigen3 3.4 NO_MODULE)\nfind_dependency(Threads)\nfind_dependency(Ceres)\ninclude(\${CMAKE_CURRENT_LIST_DIR}/hexaglideTargets.cmake)\n")
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexaglide COMPONENT development)
