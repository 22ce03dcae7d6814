# Installs the core (the `development` component) into a scratch prefix, checks the installed
# header tree against include/hexaglide/ (every core header, in its subject folder; the
# renderer's not installed), and builds and runs tests/consumer against it, with every
# installed header compiled on its own.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -P run.cmake
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)

function(must_run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

must_run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component development)

file(GLOB_RECURSE wanted RELATIVE ${SOURCE_DIR}/include ${SOURCE_DIR}/include/hexaglide/*.hpp)
list(FILTER wanted EXCLUDE REGEX "^hexaglide/render/")
file(GLOB_RECURSE installed RELATIVE ${prefix}/include ${prefix}/include/*)
list(SORT wanted)
list(SORT installed)
if(NOT wanted STREQUAL installed)
  message(FATAL_ERROR "installed headers differ from include/hexaglide/ (render/ excluded):\n"
                      "wanted:    ${wanted}\ninstalled: ${installed}")
endif()

set(checks ${WORK_DIR}/header_checks)
foreach(header IN LISTS installed)
  string(REPLACE "/" "_" name "${header}")
  file(WRITE ${checks}/${name}.cpp "#include <${header}>\n")
endforeach()

must_run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${prefix}
         -DHEADER_CHECKS=${checks})
must_run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
must_run(${WORK_DIR}/build/consumer)
message(STATUS "${out}")
