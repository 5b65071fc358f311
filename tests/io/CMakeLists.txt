find_package(TinyGLTF REQUIRED)  # the .glb test reads the mesh back
file(GLOB OROGEN_IO_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
orogen_gtest(io_tests SOURCES ${OROGEN_IO_TEST_SOURCES} LIBS orogen_io TinyGLTF::TinyGLTF LABELS io)
