# The installed program runs on its own: installs the runtime component into a
# scratch prefix outside the source tree, runs the installed hexaglide from a folder outside
# it too, and checks the thesis' Fig. 5.2, the assets it finds (its own, not the source
# tree's: the binary names no path of the source tree) and the manual page.
# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -P run.cmake
string(RANDOM LENGTH 8 tag)
set(work "/tmp/hexaglide_install_test_${tag}")
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work}/run)
set(prefix ${work}/prefix)

function(fail message)
  file(REMOVE_RECURSE ${work})
  message(FATAL_ERROR "${message}")
endfunction()

function(must_run)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${work}/run RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

function(expect text what)
  string(FIND "${out}" "${text}" at)
  if(at EQUAL -1)
    fail("${what}: '${text}' not in:\n${out}")
  endif()
endfunction()

must_run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix} --component runtime)
set(program ${prefix}/bin/hexaglide)

# The binary must not reach into the source tree for its assets.
file(STRINGS ${program} source_paths REGEX "${SOURCE_DIR}/assets")
if(source_paths)
  fail("the installed program names the source tree's assets: ${source_paths}")
endif()

must_run(${program} jacobian --pose 200,100,400,pi/6,0,0)
expect("   -0.1107    0.9838   -1.0000   90.5164  248.3758  234.3241\n" "Fig. 5.2, first row of Jac")
expect("   -0.2377    0.9258   -1.0000  325.9025  -35.4751 -110.2951\n" "Fig. 5.2, last row of Jac")
expect("det(Phi_q) = -3.59609e+07\n" "Fig. 5.2, det(Phi_q)")
expect("condition number = 4.5096" "Fig. 5.2, condition number")

# Option 8's default is the installed sample trajectory.
set(sample ${prefix}/share/hexaglide/assets/trajectories/circle.csv)
if(NOT EXISTS ${sample})
  fail("no ${sample}")
endif()
file(WRITE ${work}/menu_input "8\n\n0\n")
execute_process(COMMAND ${program} -o out INPUT_FILE ${work}/menu_input WORKING_DIRECTORY ${work}/run
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect("Enter the trajectory file [${sample}]: " "option 8's default")
must_run(${program} ik --trajectory ${sample} -o out)
expect("Wrote out/ik_actuators.csv" "ik of the installed sample")

# The manual page, and the licence where Debian wants it.
foreach(file share/man/man1/hexaglide.1.gz share/doc/hexaglide/copyright)
  if(NOT EXISTS ${prefix}/${file})
    fail("not installed: ${file}")
  endif()
endforeach()
# The installed manual page names the installed sample (the Debian package's path, its FILES
# section says where other installations have it), never a path of the build or source tree.
must_run(gzip -dc ${prefix}/share/man/man1/hexaglide.1.gz)
foreach(tree ${BUILD_DIR} ${SOURCE_DIR})
  string(REPLACE "-" "\\-" troff_tree "${tree}")
  string(FIND "${out}" "${troff_tree}" at)
  if(NOT at EQUAL -1)
    fail("the manual page names ${tree}")
  endif()
endforeach()
expect("default the sample /usr/share/hexaglide/assets/trajectories/circle.csv" "the manual page's sample")
file(REMOVE_RECURSE ${work})
