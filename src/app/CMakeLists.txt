# The app: parses, calls the core (and the renderer), reports. main.cpp only wires.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
# Line editing of the menu at a terminal: libedit (BSD licence; never GNU readline, GPL).
pkg_check_modules(LIBEDIT REQUIRED IMPORTED_TARGET libedit)

# Listed one by one: a missing file stops the configuration instead of leaving it out.
# Rooms: commands/ (the subcommands by subject: kinematics/, workspace/, dynamics/, feasibility/, ball/; each
# <name>.cpp its run, <name>_cli.cpp its flags), input/ (what users type and the files they
# give), output/ (files, pictures, reports); the file formats it shares with the Python module
# are in src/io; the menu and the command line at the top.
add_library(hexaglide_app STATIC
  cli.cpp
  exit_status.cpp
  man_page.cpp
  menu.cpp
  commands/ball/ball.cpp
  commands/ball/ball_cli.cpp
  commands/ball/ball_output.cpp
  commands/calibration/accuracy.cpp
  commands/calibration/accuracy_cli.cpp
  commands/calibration/accuracy_picture.cpp
  commands/calibration/calibrate.cpp
  commands/calibration/calibrate_cli.cpp
  commands/calibration/calibration_output.cpp
  commands/calibration/measurement_file.cpp
  commands/design/sweep.cpp
  commands/design/sweep_cli.cpp
  commands/design/sweep_csv.cpp
  commands/design/sweep_design.cpp
  commands/design/sweep_picture.cpp
  commands/design/sweep_spec.cpp
  commands/dynamics/fd.cpp
  commands/dynamics/fd_cli.cpp
  commands/dynamics/id.cpp
  commands/dynamics/id_cli.cpp
  commands/dynamics/path.cpp
  commands/dynamics/path_cli.cpp
  commands/feasibility/check.cpp
  commands/feasibility/check_cli.cpp
  commands/feasibility/check_output.cpp
  commands/feasibility/retime_output.cpp
  commands/flags.cpp
  commands/identification/identification_output.cpp
  commands/identification/identify.cpp
  commands/identification/identify_cli.cpp
  commands/identification/log_file.cpp
  commands/kinematics/batch_fk.cpp
  commands/kinematics/batch_ik.cpp
  commands/kinematics/draw.cpp
  commands/kinematics/draw_cli.cpp
  commands/kinematics/fk.cpp
  commands/kinematics/fk_all.cpp
  commands/kinematics/fk_cli.cpp
  commands/kinematics/ik_cli.cpp
  commands/kinematics/jacobian.cpp
  commands/kinematics/jacobian_cli.cpp
  commands/kinematics/motion.cpp
  commands/kinematics/video.cpp
  commands/kinematics/video_cli.cpp
  commands/workspace/certify.cpp
  commands/workspace/certify_cli.cpp
  commands/workspace/singularities.cpp
  commands/workspace/singularities_cli.cpp
  commands/workspace/workspace.cpp
  commands/workspace/workspace_cli.cpp
  input/assets.cpp
  input/closest_name.cpp
  input/line_editor.cpp
  input/prompt.cpp
  input/timed_rows.cpp
  input/value_checks.cpp
  input/values.cpp
  output/csv_rows.cpp
  output/frame_sequence.cpp
  output/interrupt_cleanup.cpp
  output/output_files.cpp
  output/pictures.cpp
  output/progress_line.cpp
  output/ply_file.cpp
  output/robot_file_output.cpp
  output/subprocess.cpp)
add_library(hexaglide::app ALIAS hexaglide_app)
hexaglide_precompile(hexaglide_app <Eigen/Dense> <filesystem> <ostream> <string> <vector>)
target_include_directories(hexaglide_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(hexaglide_app
  PUBLIC hexaglide::core hexaglide::io CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::MUPARSER
  PRIVATE PkgConfig::LIBEDIT Threads::Threads hexaglide_warnings)
# The pictures of draw, fk and video.
target_link_libraries(hexaglide_app PUBLIC hexaglide::render)
target_compile_definitions(hexaglide_app PUBLIC
  HEXAGLIDE_VERSION="${PROJECT_VERSION}"
  HEXAGLIDE_OSMESA_SONAME="${HEXAGLIDE_OSMESA_SONAME}")

add_executable(hexaglide main.cpp)
target_link_libraries(hexaglide PRIVATE hexaglide_app hexaglide_warnings)
set_target_properties(hexaglide PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The program finds its assets beside itself (input/assets.hpp): in the build tree at
# <build>/assets, a link to the source's; installed at <prefix>/share/hexaglide/assets.
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/assets ${PROJECT_BINARY_DIR}/assets SYMBOLIC)

# hexaglide(1), printed by the program itself from its --help text (man_page.hpp).
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/hexaglide.1.gz
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:hexaglide> -DOUTPUT=${PROJECT_BINARY_DIR}/hexaglide.1
          -P ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  DEPENDS hexaglide ${PROJECT_SOURCE_DIR}/cmake/man_page.cmake
  COMMENT "Making the manual page hexaglide(1)")
add_custom_target(hexaglide_man_page ALL DEPENDS ${PROJECT_BINARY_DIR}/hexaglide.1.gz)
