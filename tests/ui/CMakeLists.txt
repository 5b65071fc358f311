# Editor model tests: headless (no window, no Vulkan), the same command API the ImGui panels use.
orogen_gtest(ui_model_tests SOURCES command_stack_test.cpp editor_model_test.cpp eval_scheduler_test.cpp
             editor_settings_test.cpp LIBS orogen_editor_model LABELS ui)
