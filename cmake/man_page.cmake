# Makes the manual page: cmake -DPROGRAM=path/to/hexaglide -DOUTPUT=path/hexaglide.1 -P man_page.cmake
# writes OUTPUT (troff, from `hexaglide --man`) and OUTPUT.gz (what is installed).
execute_process(COMMAND ${PROGRAM} --man OUTPUT_FILE ${OUTPUT} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PROGRAM} --man failed (${rc}): ${err}")
endif()
# -n: no name or time stamp in the archive, so the same page gives the same bytes.
execute_process(COMMAND gzip -9nf ${OUTPUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${OUTPUT}")
endif()
