# The table-driven CLI fuzz test (issue 16 item 3, cli_fuzz.py): every option `--help` lists and every node
# parameter (orogen_fuzz_schema reads the registry) over absurd, negative, huge, non-numeric and non-finite
# values; each run works or fails with one line and exit 2. Included from tests/app/CMakeLists.txt in both trees:
#   Release: generate, analyze, compare, verify, plan, render (lavapipe) and the editor's options (no display: checked up to
#            the window, which is not opened), every value of every class;
#   ASan+UBSan (build.sh build_asan; no renderer, no editor): generate, analyze, compare, verify and plan, one value
#   per class.
add_executable(orogen_fuzz_schema ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_schema.cpp)
target_link_libraries(orogen_fuzz_schema PRIVATE orogen_core orogen_io)
orogen_project_target(orogen_fuzz_schema)

if(OROGEN_SANITIZE)
  set(OROGEN_FUZZ_ARGS --parts generate,analyze,compare,verify,plan --sample --timeout 120)
else()
  set(OROGEN_FUZZ_PARTS generate,analyze,compare,verify,plan)
  if(TARGET orogen_render)
    string(APPEND OROGEN_FUZZ_PARTS ",render")
  endif()
  if(TARGET orogen_ui)
    string(APPEND OROGEN_FUZZ_PARTS ",editor")
  endif()
  set(OROGEN_FUZZ_ARGS --parts ${OROGEN_FUZZ_PARTS} --timeout 60)
endif()
add_test(NAME cli.fuzz
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli_fuzz.py --orogen $<TARGET_FILE:orogen>
                 --schema-tool $<TARGET_FILE:orogen_fuzz_schema> --work ${CMAKE_CURRENT_BINARY_DIR}/fuzz
                 --jobs 2 ${OROGEN_FUZZ_ARGS})
set_tests_properties(cli.fuzz PROPERTIES LABELS cli TIMEOUT 900
                     ENVIRONMENT "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json")
