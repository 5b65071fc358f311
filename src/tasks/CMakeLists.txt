# orogen_tasks: the work of the CLI's commands that the Python module (src/python) shares with them, without
# their flags: the analysis report as JSON, the comparison's statistics, a document's export options and
# checks, and (with the renderer) the render request. Linked by orogen_app and the module.
set(OROGEN_TASKS_SOURCES analysis_json.cpp compare_json.cpp export_options.cpp memory_check.cpp)
if(TARGET orogen_render)
  list(APPEND OROGEN_TASKS_SOURCES render_document.cpp)
endif()
list(TRANSFORM OROGEN_TASKS_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_library(orogen_tasks STATIC ${OROGEN_TASKS_SOURCES})
target_link_libraries(orogen_tasks PUBLIC orogen_core orogen_io)
if(TARGET orogen_render)
  target_link_libraries(orogen_tasks PUBLIC orogen_render)
endif()
orogen_project_target(orogen_tasks)
