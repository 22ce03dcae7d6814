# The file formats and the wording shared by the program (src/app) and the Python module
# (src/python), below both, so that they read robot files, force tables, CSV tables and
# tolerances alike and word numbers and unreachable poses alike; neither part of the other.
find_package(nlohmann_json 3 REQUIRED)

# Listed one by one: a missing file stops the configuration instead of leaving it out.
add_library(hexaglide_io STATIC
  csv.cpp
  force_table.cpp
  json_file.cpp
  parameter_list.cpp
  report_format.cpp
  robot_file.cpp
  tolerances_file.cpp)
add_library(hexaglide::io ALIAS hexaglide_io)
# Included as "io/<name>.hpp".
target_include_directories(hexaglide_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(hexaglide_io PUBLIC hexaglide::core nlohmann_json::nlohmann_json PRIVATE hexaglide_warnings)
set_target_properties(hexaglide_io PROPERTIES POSITION_INDEPENDENT_CODE ON)  # linked into the Python module
hexaglide_precompile(hexaglide_io <Eigen/Dense> <string> <vector>)
