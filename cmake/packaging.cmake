# Installation and the Debian packages, in two components (three with the Python module):
# - runtime (the package hexaglide): the program, its assets, hexaglide(1), the licence;
# - development (hexaglide-dev): the core library, its headers and CMake package
#   (rules in src/core/CMakeLists.txt), for find_package(hexaglide) in a controller;
# - python (python3-hexaglide): the module `hexaglide` for Debian's python3 (rules in
#   src/python/CMakeLists.txt), when it is built.
#   cmake --install BUILD --prefix PREFIX [--component runtime|development|python]
#   cpack -G DEB (in BUILD; scripts/package.sh does it and checks the result)
include(GNUInstallDirs)

install(TARGETS hexaglide RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
# input/assets.hpp looks for <bin>/../share/hexaglide/assets.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hexaglide/assets COMPONENT runtime)
install(FILES ${PROJECT_BINARY_DIR}/hexaglide.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
# Debian wants the licence as /usr/share/doc/<package>/copyright.
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/hexaglide
        RENAME copyright COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/hexaglide-dev
        RENAME copyright COMPONENT development)

set(CPACK_PACKAGE_NAME hexaglide)
set(CPACK_PACKAGE_VENDOR "the hexaglide developers")
set(CPACK_PACKAGE_CONTACT "the hexaglide developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # hexaglide_0.1.0_amd64.deb, hexaglide-dev_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME hexaglide)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps sees only linked libraries: libOSMesa is loaded with dlopen by the first
# picture (src/render/gl/osmesa_context.cpp), so it is declared here.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "libosmesa6")
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "ffmpeg")  # video --mp4
# The extended description (the synopsis is CPACK_PACKAGE_DESCRIPTION_SUMMARY); one string:
# separate arguments would be a CMake list, joined with ';'.
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
    "The program of the eight-option menu of the thesis' MainHexaglide, with subcommands for\n\
scripts and JSON output, batch inverse and forward kinematics of long logs, and pictures\n\
and videos of the robot drawn off-screen with OSMesa.")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME hexaglide-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS "libeigen3-dev (>= 3.4), libceres-dev")  # the static core links Ceres
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "The core of hexaglide as a static library with its headers and CMake package\n\
(find_package(hexaglide), target hexaglide::core): inverse kinematics, the Jacobian,\n\
forward kinematics and the workspace check with no heap allocation, for a controller.")
if(HEXAGLIDE_HAS_PYTHON)
  list(APPEND CPACK_COMPONENTS_ALL python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_NAME python3-hexaglide)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SECTION python)
  set(CPACK_DEBIAN_PYTHON_PACKAGE_SHLIBDEPS ON)
  # The module is built for one Python version (its file name says which) against NumPy's ABI.
  set(CPACK_DEBIAN_PYTHON_PACKAGE_DEPENDS
      "python3 (>= ${HEXAGLIDE_PYTHON_VERSION}), python3 (<< ${HEXAGLIDE_PYTHON_NEXT_VERSION}), python3-numpy")
  set(CPACK_COMPONENT_PYTHON_DESCRIPTION
      "The core of hexaglide as the Python module `hexaglide`, on NumPy arrays: inverse and\n\
forward kinematics, the Jacobian, the workspace, singularities and their proofs, forward and\n\
inverse dynamics, and the ball on the platform with a controller of one's own in the loop.")
endif()
include(CPack)
