find_package(TinyGLTF REQUIRED)  # the .glb test reads the mesh back
file(GLOB OROGEN_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orogen_gtest(io_tests SOURCES ${OROGEN_IO_TEST_SOURCES} LIBS orogen_io TinyGLTF::TinyGLTF LABELS io)
# Its own binary: it replaces operator new/delete with counting ones (tests/common/counting_new.cpp).
orogen_gtest(io_memory_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/image_memory_check.cpp
             ${CMAKE_CURRENT_SOURCE_DIR}/../common/counting_new.cpp LIBS orogen_io LABELS io)
