# orogen_io: project files (tinyxml2), heightmap/image import-export (OpenImageIO), mesh export.
file(GLOB_RECURSE OROGEN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orogen_io STATIC ${OROGEN_IO_SOURCES})
target_link_libraries(orogen_io PUBLIC orogen_core)
orogen_project_target(orogen_io)
