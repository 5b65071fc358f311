# Editor model tests: headless (no window, no Vulkan), the same command API the ImGui panels use.
orogen_gtest(ui_model_tests SOURCES command_stack_test.cpp editor_model_test.cpp eval_scheduler_test.cpp
             editor_settings_test.cpp comparison_test.cpp graph_canvas_test.cpp editor_layout_test.cpp
             stamp_editor_test.cpp brush_stroke_test.cpp LIBS orogen_editor_model LABELS ui)

# GUI smoke test: the real editor under Xvfb on lavapipe with validation on (tests/ui/gui_smoke.sh).
find_program(OROGEN_XVFB_RUN xvfb-run)
if(TARGET orogen_ui AND TARGET orogen AND OROGEN_XVFB_RUN)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OROGEN_STB REQUIRED IMPORTED_TARGET stb)
  add_executable(gui_shot_check gui_shot_check.cpp)
  target_link_libraries(gui_shot_check PRIVATE PkgConfig::OROGEN_STB)
  orogen_project_target(gui_shot_check)
  # Can this process present through MIT-SHM on the test's X server? (gui_common.sh: check_present)
  pkg_check_modules(OROGEN_GUI_X11 REQUIRED IMPORTED_TARGET x11 xext)
  add_executable(gui_shm_probe gui_shm_probe.cpp)
  target_link_libraries(gui_shm_probe PRIVATE PkgConfig::OROGEN_GUI_X11)
  orogen_project_target(gui_shm_probe)
  set(OROGEN_GUI_PROBE_ENV OROGEN_SHM_PROBE=$<TARGET_FILE:gui_shm_probe>)
  # Comparison mode (issue 15): View > Compare..., difference and side by side, by real X11 input.
  add_executable(gui_compare_check gui_compare_check.cpp)
  target_link_libraries(gui_compare_check PRIVATE PkgConfig::OROGEN_STB)
  orogen_project_target(gui_compare_check)
  add_test(NAME gui.compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_compare.sh $<TARGET_FILE:orogen>
                                    $<TARGET_FILE:gui_compare_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-compare)
  set_tests_properties(gui.compare PROPERTIES LABELS gui TIMEOUT 600)
  add_test(NAME gui.smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_smoke.sh $<TARGET_FILE:orogen>
                                  $<TARGET_FILE:gui_shot_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-smoke)
  set_tests_properties(gui.smoke PROPERTIES LABELS gui TIMEOUT 240 ENVIRONMENT ${OROGEN_GUI_PROBE_ENV})
  # The same under window resizes during the run (swapchain recreation with the 3D view and ImGui).
  add_test(NAME gui.resize COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_resize.sh $<TARGET_FILE:orogen>
                                   $<TARGET_FILE:gui_shot_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-resize)
  set_tests_properties(gui.resize PROPERTIES LABELS gui TIMEOUT 240 ENVIRONMENT ${OROGEN_GUI_PROBE_ENV})
  # Orbit, zoom, pan, F and double-click driven by real X11 input.
  add_test(NAME gui.camera COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_camera.sh $<TARGET_FILE:orogen>
                                   ${CMAKE_CURRENT_BINARY_DIR}/gui-camera)
  set_tests_properties(gui.camera PROPERTIES LABELS gui TIMEOUT 300)
  # Path points added, dragged and undone in the 3D view by real X11 input.
  add_test(NAME gui.path_edit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_path_edit.sh $<TARGET_FILE:orogen>
                                      ${CMAKE_CURRENT_BINARY_DIR}/gui-path-edit)
  set_tests_properties(gui.path_edit PROPERTIES LABELS gui TIMEOUT 300)
  # The stamp's handle: its centre dragged, its knob turned and both undone, by real X11 input.
  add_test(NAME gui.stamp_edit COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_stamp_edit.sh $<TARGET_FILE:orogen>
                                       ${CMAKE_CURRENT_BINARY_DIR}/gui-stamp-edit)
  set_tests_properties(gui.stamp_edit PROPERTIES LABELS gui TIMEOUT 300)
  # Sculpt strokes brushed in the 3D view by real X11 input: raise, smooth, lower, undo, redo, save, reopen, and
  # the editor's export equal to `orogen generate` on the saved project.
  add_test(NAME gui.brush COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_brush.sh $<TARGET_FILE:orogen>
                                  ${CMAKE_CURRENT_BINARY_DIR}/gui-brush)
  set_tests_properties(gui.brush PROPERTIES LABELS gui TIMEOUT 300)
  # The graph canvas driven by real X11 input: add a node from the right-click menu by typing, link it, refuse
  # a cycle, detach, duplicate, box select and delete; each run saved with Ctrl+S and the file checked.
  add_test(NAME gui.graph COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_graph.sh $<TARGET_FILE:orogen>
                                  ${CMAKE_CURRENT_BINARY_DIR}/gui-graph)
  set_tests_properties(gui.graph PROPERTIES LABELS gui TIMEOUT 300)
  # The panels as splits (issue 29 item 5): the graph below or beside the 3D view, never over it; dragged
  # splitters kept in editor.ini across a restart; damaged values give the default layout.
  add_test(NAME gui.layout COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_layout.sh $<TARGET_FILE:orogen>
                                   $<TARGET_FILE:gui_shot_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-layout)
  set_tests_properties(gui.layout PROPERTIES LABELS gui TIMEOUT 300)
  # The image node in the editor: a project that generate evaluates shows; a missing file ends the run with
  # the error instead of a 120 s wait.
  add_test(NAME gui.image_node COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_image_node.sh $<TARGET_FILE:orogen>
                                       ${CMAKE_CURRENT_BINARY_DIR}/gui-image-node)
  set_tests_properties(gui.image_node PROPERTIES LABELS gui TIMEOUT 300)
  # --gpu on the editor too (it read only OROGEN_GPU): an index past the devices is a usage error.
  add_test(NAME gui.bad_gpu COMMAND ${OROGEN_XVFB_RUN} -a ${OROGEN_EXPECT} 2 "^error: --gpu 7: only 1 Vulkan device" --lines 1
                                    -- $<TARGET_FILE:orogen> --gpu 7 --frames 1)
  set_tests_properties(gui.bad_gpu PROPERTIES LABELS gui TIMEOUT 60
                       ENVIRONMENT "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}")
  # File > Export of a 4097^2 terrain runs on a worker: frames keep coming while it runs.
  add_test(NAME gui.export COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_export.sh $<TARGET_FILE:orogen>
                                   ${CMAKE_CURRENT_BINARY_DIR}/gui-export)
  set_tests_properties(gui.export PROPERTIES LABELS gui TIMEOUT 300)
  # The editor takes generate's --preset/--size/--seed/--sea-level/--set (issue 16 item 5): the same heights, modified.
  add_test(NAME gui.document_flags COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_document_flags.sh $<TARGET_FILE:orogen>
                                           ${CMAKE_CURRENT_BINARY_DIR}/gui-document-flags)
  set_tests_properties(gui.document_flags PROPERTIES LABELS gui TIMEOUT 300 ENVIRONMENT "${OROGEN_GUI_PROBE_ENV}")
  # Failure injection at the editor's Vulkan creation points (every 9th): one error line, nothing leaked.
  add_test(NAME gui.fault COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_fault.sh $<TARGET_FILE:orogen>
                                  ${CMAKE_CURRENT_BINARY_DIR}/gui-fault)
  add_test(NAME gui.fault_swapchain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_fault.sh $<TARGET_FILE:orogen>
                                            ${CMAKE_CURRENT_BINARY_DIR}/gui-fault-sc)
  set_tests_properties(gui.fault PROPERTIES LABELS gui TIMEOUT 600)
  set_tests_properties(gui.fault_swapchain PROPERTIES LABELS gui TIMEOUT 600 ENVIRONMENT OROGEN_PRESENT=swapchain)
  # The same through the Vulkan swapchain (the path GPUs and non-X11 windows take).
  add_test(NAME gui.smoke_swapchain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_smoke.sh $<TARGET_FILE:orogen>
                                            $<TARGET_FILE:gui_shot_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-smoke-sc)
  add_test(NAME gui.resize_swapchain COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_resize.sh $<TARGET_FILE:orogen>
                                             $<TARGET_FILE:gui_shot_check> ${CMAKE_CURRENT_BINARY_DIR}/gui-resize-sc)
  set_tests_properties(gui.smoke_swapchain gui.resize_swapchain PROPERTIES LABELS gui TIMEOUT 240
                       ENVIRONMENT OROGEN_PRESENT=swapchain)
endif()

# The panels driven headless: an ImGui context without a window or GPU (tests/ui/panels_test.cpp).
if(TARGET orogen_ui)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(OROGEN_TEST_IMGUI REQUIRED IMPORTED_TARGET imgui)
  orogen_gtest(ui_panel_tests SOURCES panels_test.cpp LIBS orogen_ui PkgConfig::OROGEN_TEST_IMGUI LABELS ui)
endif()

# The terrain history (ui/history.hpp) through the editor model, with io's project format.
orogen_gtest(ui_history_tests SOURCES history_test.cpp LIBS orogen_editor_model LABELS ui)

# The History panel by real X11 input: pick, restore, undo; the history reloads and a damaged one is set aside.
if(TARGET orogen_ui AND TARGET orogen AND OROGEN_XVFB_RUN)
  add_test(NAME gui.history COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_history.sh $<TARGET_FILE:orogen>
                                    ${CMAKE_CURRENT_BINARY_DIR}/gui-history)
  set_tests_properties(gui.history PROPERTIES LABELS gui TIMEOUT 300)
endif()
if(TARGET orogen_ui)
  orogen_gtest(ui_history_panel_tests SOURCES history_panel_test.cpp LIBS orogen_ui PkgConfig::OROGEN_TEST_IMGUI LABELS ui)
endif()

# Numbers, not a test: the longest UI-thread call during a history restore from disk and a compare started
# twice (tests/ui/ui_wait_timing.cpp; docs/history.md).
# -DOROGEN_WAIT_TIMING_OLD_API=ON builds it against the old std::future Comparison API (the baseline).
add_executable(ui_wait_timing ui_wait_timing.cpp)
target_link_libraries(ui_wait_timing PRIVATE orogen_editor_model)
if(OROGEN_WAIT_TIMING_OLD_API)
  target_compile_definitions(ui_wait_timing PRIVATE OROGEN_OLD_COMPARISON_API)
endif()
orogen_project_target(ui_wait_timing)
