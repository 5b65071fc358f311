find_package(CLI11 REQUIRED)
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/gen/app/version.hpp @ONLY)

file(GLOB OROGEN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM OROGEN_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# Everything but main() lives in a library so tests can drive the CLI in-process too.
add_library(orogen_app STATIC ${OROGEN_APP_SOURCES})
target_include_directories(orogen_app PUBLIC ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_BINARY_DIR}/gen)
target_link_libraries(orogen_app PUBLIC orogen_core orogen_io orogen_tasks CLI11::CLI11)
if(TARGET orogen_render)
  target_link_libraries(orogen_app PUBLIC orogen_render)
  target_compile_definitions(orogen_app PUBLIC OROGEN_HAVE_RENDER=1)
endif()
if(TARGET orogen_ui)
  target_link_libraries(orogen_app PUBLIC orogen_ui)
  target_compile_definitions(orogen_app PUBLIC OROGEN_HAVE_UI=1)
endif()
orogen_project_target(orogen_app)

add_executable(orogen main.cpp)
target_link_libraries(orogen PRIVATE orogen_app)
orogen_project_target(orogen)
# The binary lands at build/orogen (tests and build.sh run it there).
set_target_properties(orogen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
