# The Python module's tests (pytest, python3-pytest): the built module on PYTHONPATH, the
# program beside it for the comparisons with the batch commands.
add_test(NAME python_module
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=$<TARGET_FILE_DIR:hexaglide_python>
          HEXAGLIDE_PROGRAM=$<TARGET_FILE:hexaglide> HEXAGLIDE_ASSETS=${PROJECT_SOURCE_DIR}/assets
          PYTHONDONTWRITEBYTECODE=1
          ${HEXAGLIDE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_module_installed
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPYTHON=${HEXAGLIDE_PYTHON_EXECUTABLE}
          -DPYTHON_DIR=${HEXAGLIDE_PYTHON_INSTALL_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_module.cmake)
add_test(NAME python_module_links_no_part_of_the_program
  COMMAND ${CMAKE_COMMAND} -DMODULE=$<TARGET_FILE:hexaglide_python> -P ${CMAKE_CURRENT_SOURCE_DIR}/module_symbols.cmake)
# Started among the first by `ctest -j` (its cost, in seconds, before CTestCostData.txt has
# any): defined last, it ran last, 13 s with one of the two cores idle.
set_tests_properties(python_module PROPERTIES COST 15)
