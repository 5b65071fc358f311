# The Python module's tests (label python): plain unittest files run by Debian's interpreter against the
# module in build/python; the orogen binary for the CLI's messages and files.
if(NOT TARGET orogen_python)
  return()
endif()
foreach(name api bits cancel fork inputs leak memory speed)
  add_test(NAME python.${name}
           COMMAND ${OROGEN_PYTHON_EXECUTABLE} -m unittest -v test_${name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python
                       ENVIRONMENT "OROGEN_PYTHONPATH=${PROJECT_BINARY_DIR}/python;OROGEN_BIN=$<TARGET_FILE:orogen>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
set_tests_properties(python.speed python.cancel PROPERTIES RUN_SERIAL TRUE)
# One malloc arena: whichever worker thread first frees into a new arena would otherwise step the resident
# size by an arena's pages at a moment that depends on the machine's load (seen once: a +8 MiB step), which is
# not a per-call leak. With one arena, growth after the first 10 calls is what the calls keep.
set_property(TEST python.leak APPEND PROPERTY ENVIRONMENT "MALLOC_ARENA_MAX=1")
