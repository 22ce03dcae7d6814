# The docs' examples, run (docs/tests.md "The docs' examples"): every `console` block of
# README.md and docs/*.md with the built program, the `python` blocks with the built module,
# and README.md's length and links. In the Release pass only: it checks what the pages say,
# which the sanitizer build would not check better, at several times the cost.
if(HEXAGLIDE_HAS_PYTHON)
  add_test(NAME doc_examples
    COMMAND ${HEXAGLIDE_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_examples.py
            --program $<TARGET_FILE:hexaglide> --source ${PROJECT_SOURCE_DIR}
            --python-path $<TARGET_FILE_DIR:hexaglide_python>)
else()
  find_package(Python3 3.9 COMPONENTS Interpreter REQUIRED)
  add_test(NAME doc_examples
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_doc_examples.py
            --program $<TARGET_FILE:hexaglide> --source ${PROJECT_SOURCE_DIR})
endif()
