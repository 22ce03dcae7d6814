# The core: robot model, kinematics, dynamics. No I/O, no terminal, no pictures.
# Listed one by one: a missing file stops the configuration instead of leaving it out.
add_library(hexaglide_core STATIC
  model/robot.cpp
  kinematics/pose.cpp
  kinematics/inverse_kinematics.cpp
  kinematics/jacobian.cpp
  kinematics/lu_bounds.cpp
  kinematics/forward_kinematics.cpp
  kinematics/motion.cpp
  workspace/pose_check.cpp)
add_library(hexaglide::core ALIAS hexaglide_core)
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
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hexaglide DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(EXPORT hexaglideTargets NAMESPACE hexaglide:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexaglide
  COMPONENT development)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfig.cmake
  "include(CMakeFindDependencyMacro)\nfind_dependency(Eigen3 3.4 NO_MODULE)\ninclude(\${CMAKE_CURRENT_LIST_DIR}/hexaglideTargets.cmake)\n")
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hexaglideConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexaglide COMPONENT development)
