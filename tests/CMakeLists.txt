include(GoogleTest)

# orogen_gtest(NAME SOURCES... LIBS ...): a GoogleTest program whose tests ctest lists one by one.
function(orogen_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  orogen_project_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}"
                       ENVIRONMENT "OROGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

set(OROGEN_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})
# expect.sh RC REGEX -- CMD...: runs CMD, checks its exit code and that stdout+stderr match REGEX.
set(OROGEN_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/app/expect.sh)

add_subdirectory(core)
add_subdirectory(io)
if(TARGET orogen)
  add_subdirectory(app)
  add_subdirectory(python)
endif()
if(TARGET orogen_render AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
if((TARGET orogen_ui OR TARGET orogen_editor_model) AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/ui/CMakeLists.txt)
  add_subdirectory(ui)
endif()
if(TARGET orogen AND TARGET orogen_blender_addon)
  add_subdirectory(blender)
endif()
