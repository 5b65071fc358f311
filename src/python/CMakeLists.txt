# The Python module `orogen` (pybind11 from Debian's pybind11-dev): one extension module built into
# build/python/ with its stubs (orogen.pyi) beside it, for Debian's /usr/bin/python3 (3.11; Debian's Blender
# runs that ABI). Skipped, with a message, when pybind11 or Python 3 with NumPy is missing, and in the
# sanitizer tree. docs/python.md.
if(OROGEN_SANITIZE)
  message(STATUS "Python module orogen: not built in the sanitizer tree")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # the PATH's python3 may be another one, without NumPy
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
find_package(pybind11 CONFIG QUIET)
if(NOT Python3_FOUND OR NOT Python3_NumPy_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module orogen: not built (needs pybind11-dev, python3-dev and python3-numpy; found: "
                 "pybind11 ${pybind11_FOUND}, Python ${Python3_VERSION}, NumPy ${Python3_NumPy_FOUND})")
  return()
endif()
message(STATUS "Python module orogen: building for ${Python3_EXECUTABLE} ${Python3_VERSION} into ${PROJECT_BINARY_DIR}/python")

# The libraries the module links need position-independent code. -fno-semantic-interposition keeps -fPIC code
# as fast as before: calls between the libraries' own functions stay direct and inlinable.
set(OROGEN_PIC_LIBS orogen_core orogen_io orogen_tasks)
if(TARGET orogen_render)
  list(APPEND OROGEN_PIC_LIBS orogen_render)
endif()
foreach(lib ${OROGEN_PIC_LIBS})
  set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
endforeach()

Python3_add_library(orogen_python MODULE WITH_SOABI
                    module.cpp py_document.cpp py_evaluate.cpp py_tasks.cpp)
target_link_libraries(orogen_python PRIVATE orogen_tasks pybind11::headers)
target_compile_definitions(orogen_python PRIVATE OROGEN_VERSION="${PROJECT_VERSION}")
if(TARGET orogen_render)
  target_compile_definitions(orogen_python PRIVATE OROGEN_HAVE_RENDER=1)
endif()
set_target_properties(orogen_python PROPERTIES OUTPUT_NAME orogen LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
                                               CXX_VISIBILITY_PRESET hidden)
orogen_project_target(orogen_python)
# The stubs beside the module (editors' completion, help()).
add_custom_command(TARGET orogen_python POST_BUILD
                   COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/orogen.pyi
                           ${PROJECT_BINARY_DIR}/python/orogen.pyi
                   VERBATIM)
set(OROGEN_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")

# `cmake --install build --component python`: the module and its stubs into the system Python's site folder
# (default /usr/local/lib/python3/dist-packages, which Debian's python3 reads).
set(OROGEN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where `cmake --install --component python` puts the module (relative: under CMAKE_INSTALL_PREFIX)")
install(TARGETS orogen_python LIBRARY DESTINATION ${OROGEN_PYTHON_INSTALL_DIR} COMPONENT python EXCLUDE_FROM_ALL)
install(FILES orogen.pyi DESTINATION ${OROGEN_PYTHON_INSTALL_DIR} COMPONENT python EXCLUDE_FROM_ALL)
