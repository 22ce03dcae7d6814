# The Python module links no part of the command-line program (docs/python.md "Install"): its
# symbols name the core, the file formats (hexaglide::io) and pybind11, never hexaglide::app.
# Run as cmake -DMODULE=<the module's .so> -P module_symbols.cmake.
find_program(NM nm REQUIRED)
execute_process(COMMAND ${NM} -C ${MODULE} OUTPUT_VARIABLE symbols RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm ${MODULE} failed (${status})")
endif()
string(FIND "${symbols}" "hexaglide::io::" io_at)
if(io_at EQUAL -1)
  message(FATAL_ERROR "${MODULE} holds no hexaglide::io symbol: is this the module?")
endif()
string(REGEX MATCHALL "[^\n]*hexaglide::app::[^\n]*" app_symbols "${symbols}")
list(LENGTH app_symbols count)
if(count GREATER 0)
  list(GET app_symbols 0 first)
  message(FATAL_ERROR "the Python module holds ${count} symbols of the program (src/app), e.g. ${first}")
endif()
