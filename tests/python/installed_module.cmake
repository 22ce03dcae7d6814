# The installed Python module on its own: installs the `python` component into a scratch
# prefix, then imports it with the prefix's dist-packages on the path from a folder outside the
# source and build trees, and checks the thesis' Fig. 5.2 through it.
# cmake -DBUILD_DIR=... -DPYTHON=... -DPYTHON_DIR=... -P installed_module.cmake
string(RANDOM LENGTH 8 tag)
set(work "/tmp/hexaglide_python_install_${tag}")
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/run)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${work}/prefix --component python
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  file(REMOVE_RECURSE ${work})
  message(FATAL_ERROR "install failed: ${out}\n${err}")
endif()
set(script "import hexaglide, math, os
assert os.path.dirname(hexaglide.__file__) == os.environ['PYTHONPATH'], hexaglide.__file__
j = hexaglide.jacobian(hexaglide.Robot(), [200, 100, 400, math.pi / 6, 0, 0])
print(' '.join(f'{v:.4f}' for v in j.jac[0]), f'{j.det_phi_q:.5e}')")
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${work}/prefix/${PYTHON_DIR} PYTHONNOUSERSITE=1
                        ${PYTHON} -c "${script}"
                WORKING_DIRECTORY ${work}/run RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REMOVE_RECURSE ${work})
if(NOT rc EQUAL 0 OR NOT out STREQUAL "-0.1107 0.9838 -1.0000 90.5164 248.3758 234.3241 -3.59609e+07\n")
  message(FATAL_ERROR "the installed module did not give Fig. 5.2 (${rc}):\n${out}\n${err}")
endif()
