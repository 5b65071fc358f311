# The Blender add-on, headless in Debian's Blender (run_blender_test.sh; skipped with a message without it).
add_test(NAME blender.addon
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_blender_test.sh $<TARGET_FILE:orogen>
                 ${PROJECT_BINARY_DIR}/orogen_terrain.zip)
set_tests_properties(blender.addon PROPERTIES LABELS blender SKIP_RETURN_CODE 77 TIMEOUT 300)
