# orogen_editor_model: the editor without a window (commands, undo, evaluation scheduling, settings,
# autosave). Builds and tests headless: no Vulkan, GLFW or ImGui.
add_library(orogen_editor_model STATIC
  background_task.cpp command_stack.cpp edit_commands.cpp editor_model.cpp editor_model_history.cpp editor_settings.cpp
  eval_scheduler.cpp
  comparison.cpp history.cpp graph_canvas.cpp editor_layout.cpp
  stamp_edit.cpp)
target_include_directories(orogen_editor_model PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orogen_editor_model PUBLIC orogen_core orogen_io Threads::Threads)
# The io-backed project codec, once io's project format exists in the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/src/io/project.cpp)
  target_sources(orogen_editor_model PRIVATE project_codec.cpp)
  target_compile_definitions(orogen_editor_model PUBLIC OROGEN_HAVE_PROJECT_IO=1)
endif()
target_sources(orogen_editor_model PRIVATE brush_stroke.cpp)  # the 3D view's brush, headless
orogen_project_target(orogen_editor_model)

# orogen_ui: the window, the ImGui panels and the 3D viewport on top of the model and the renderer.
if(TARGET orogen_render)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OROGEN_IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(OROGEN_GLFW REQUIRED IMPORTED_TARGET glfw3)
  # X11 + MIT-SHM (libx11-dev, libxext-dev): x11_present.cpp, the software-device present path.
  pkg_check_modules(OROGEN_X11 REQUIRED IMPORTED_TARGET x11 xext)
  add_library(orogen_ui STATIC editor_app.cpp panels.cpp panel_common.cpp panel_menu.cpp panel_stack.cpp
                               panel_parameters.cpp panel_terrain.cpp panel_materials.cpp panel_view.cpp panel_info.cpp
                               panel_dialogs.cpp panel_compare.cpp panel_graph.cpp panel_graph_draw.cpp panel_history.cpp platform_glfw.cpp path_editor.cpp viewport.cpp window_renderer.cpp
                               x11_present.cpp stamp_editor.cpp)
  target_link_libraries(orogen_ui PUBLIC orogen_editor_model orogen_render orogen_io
                        PRIVATE PkgConfig::OROGEN_IMGUI PkgConfig::OROGEN_GLFW PkgConfig::OROGEN_X11)
  target_sources(orogen_ui PRIVATE brush_editor.cpp viewport_region.cpp)  # brushing in the 3D view
  orogen_project_target(orogen_ui)
endif()
