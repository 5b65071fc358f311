# orogen_editor_model: the editor without a window (commands, undo, evaluation scheduling, settings,
# autosave). Builds and tests headless: no Vulkan, GLFW or ImGui.
add_library(orogen_editor_model STATIC
  command_stack.cpp edit_commands.cpp editor_model.cpp editor_settings.cpp eval_scheduler.cpp)
target_include_directories(orogen_editor_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orogen_editor_model PUBLIC orogen_core orogen_io Threads::Threads)
# The io-backed project codec, once io's project format exists in the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/src/io/project.cpp)
  target_sources(orogen_editor_model PRIVATE project_codec.cpp)
  target_compile_definitions(orogen_editor_model PUBLIC OROGEN_HAVE_PROJECT_IO=1)
endif()
orogen_project_target(orogen_editor_model)
