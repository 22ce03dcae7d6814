# The app: parses, calls the core (and the renderer), reports. main.cpp only wires.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)

file(GLOB HEXAGLIDE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HEXAGLIDE_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(NOT HEXAGLIDE_APP_SOURCES)
  return()
endif()
add_library(hexaglide_app STATIC ${HEXAGLIDE_APP_SOURCES})
add_library(hexaglide::app ALIAS hexaglide_app)
target_include_directories(hexaglide_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexaglide_app
  PUBLIC hexaglide::core CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::MUPARSER
  PRIVATE hexaglide_warnings)
# The pictures of draw, fk and video.
target_link_libraries(hexaglide_app PUBLIC hexaglide::render)
target_compile_definitions(hexaglide_app PUBLIC
  HEXAGLIDE_VERSION="${PROJECT_VERSION}"
  HEXAGLIDE_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(hexaglide main.cpp)
  target_link_libraries(hexaglide PRIVATE hexaglide_app hexaglide_warnings)
  set_target_properties(hexaglide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()
