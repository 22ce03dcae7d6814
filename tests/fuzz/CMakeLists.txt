# Fuzzing harnesses (README.md here). Each harness is one LLVMFuzzerTestOneInput and
# its seed corpus tests/fuzz/<name>/ (which also keeps every input that ever crashed it).
# Built two ways from the same source:
# - HEXAGLIDE_FUZZ=ON (scripts/fuzz.sh, clang): fuzz_<name>, a libFuzzer program;
# - otherwise: fuzz_replay_<name>, a plain program that feeds every file of the corpus to the
#   harness once, run by CTest in the Release and the sanitizer builds of scripts/test.sh.

# hexaglide_fuzzer(NAME SOURCE [COMPILE_DEFINITION...])
function(hexaglide_fuzzer name source)
  if(HEXAGLIDE_FUZZ)
    set(target fuzz_${name})
    add_executable(${target} ${source})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target fuzz_replay_${name})
    add_executable(${target} ${source} replay_main.cpp)
    add_test(NAME ${target} COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE ${ARGN})
  target_link_libraries(${target} PRIVATE hexaglide::app hexaglide_warnings)
endfunction()

hexaglide_fuzzer(values values_fuzz.cpp)
hexaglide_fuzzer(robot_json robot_json_fuzz.cpp)
hexaglide_fuzzer(menu_lines menu_lines_fuzz.cpp)
# CSV formats read with CsvReader, one line each: the harness' name and the columns constant of
# src/io/csv.hpp (a new format: one more line and a seed folder tests/fuzz/<name>/).
hexaglide_fuzzer(csv_pose_trajectory csv_fuzz.cpp HEXAGLIDE_CSV_COLUMNS=kPoseColumns)
hexaglide_fuzzer(csv_slider_log csv_fuzz.cpp HEXAGLIDE_CSV_COLUMNS=kActuatorColumns)
hexaglide_fuzzer(csv_ball_path csv_fuzz.cpp HEXAGLIDE_CSV_COLUMNS=kBallPathColumns)
# Force files: the table on top of the CSV reader (times increasing, interpolation).
hexaglide_fuzzer(force_table force_table_fuzz.cpp)
