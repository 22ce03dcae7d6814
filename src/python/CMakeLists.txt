# The Python module `hexaglide` (docs/python.md): the core on NumPy arrays, through pybind11.
# Built for Debian's python3 (/usr/bin/python3, whose python3-numpy the package depends on)
# unless Python3_EXECUTABLE says otherwise; left out, with a message, when pybind11, the
# Python headers or NumPy are missing.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "hexaglide: no Python module (needs python3-dev, python3-numpy and pybind11-dev)")
  return()
endif()
include(GNUInstallDirs)
set(HEXAGLIDE_HAS_PYTHON ON PARENT_SCOPE)
set(HEXAGLIDE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
set(HEXAGLIDE_PYTHON_VERSION ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR} PARENT_SCOPE)
math(EXPR next_minor "${Python3_VERSION_MINOR} + 1")
set(HEXAGLIDE_PYTHON_NEXT_VERSION ${Python3_VERSION_MAJOR}.${next_minor} PARENT_SCOPE)

# Listed one by one: a missing file stops the configuration instead of leaving it out.
# NO_EXTRAS: no link-time optimisation (its serial link costs more than it gains in a module
# whose work is in the core).
pybind11_add_module(hexaglide_python MODULE NO_EXTRAS
  arrays.cpp
  ball_binding.cpp
  calibration_binding.cpp
  identification_binding.cpp
  certify_binding.cpp
  dynamics_binding.cpp
  kinematics_binding.cpp
  module.cpp
  property_repr.cpp
  robot_binding.cpp
  workspace_binding.cpp)
set_target_properties(hexaglide_python PROPERTIES OUTPUT_NAME hexaglide LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/module)
target_link_libraries(hexaglide_python PRIVATE hexaglide::core hexaglide::io Python3::NumPy hexaglide_warnings)
target_compile_definitions(hexaglide_python PRIVATE HEXAGLIDE_VERSION="${PROJECT_VERSION}")
hexaglide_precompile(hexaglide_python <pybind11/pybind11.h> <pybind11/numpy.h> <pybind11/stl.h> <Eigen/Dense>)

# Debian's layout: /usr/lib/python3/dist-packages for the package, and for any other prefix
# lib/python3.X/dist-packages, which Debian's python3 also searches under /usr/local.
# -DHEXAGLIDE_PYTHON_INSTALL_DIR=... (relative to the prefix) chooses another.
if(NOT DEFINED HEXAGLIDE_PYTHON_INSTALL_DIR)
  if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
    set(HEXAGLIDE_PYTHON_INSTALL_DIR lib/python3/dist-packages)
  else()
    set(HEXAGLIDE_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages)
  endif()
endif()
set(HEXAGLIDE_PYTHON_INSTALL_DIR ${HEXAGLIDE_PYTHON_INSTALL_DIR} PARENT_SCOPE)
install(TARGETS hexaglide_python LIBRARY DESTINATION ${HEXAGLIDE_PYTHON_INSTALL_DIR} COMPONENT python)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/python3-hexaglide
        RENAME copyright COMPONENT python)
