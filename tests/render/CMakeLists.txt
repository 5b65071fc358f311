# Render tests: headless on lavapipe (pinned), validation on, private XDG_RUNTIME_DIR. Kept small: lavapipe
# on 2 cores is slow. Set OROGEN_TEST_OUTPUT=DIR to keep the pictures.
set(OROGEN_RENDER_TEST_ENV
    "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
    "OROGEN_VALIDATION=1"
    "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg)

find_package(PkgConfig REQUIRED)
pkg_check_modules(OROGEN_RTEST_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
add_executable(render_tests render_test.cpp mesh_test.cpp golden_test.cpp render_test_util.cpp)
target_link_libraries(render_tests PRIVATE orogen_render orogen_io PkgConfig::OROGEN_RTEST_OIIO GTest::gtest
                                           GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
orogen_project_target(render_tests)
# The ICD pin and XDG_RUNTIME_DIR are set by render_test_util.cpp itself (unless already set): a list in
# gtest_discover_tests' ENVIRONMENT property does not survive its quoting.
target_compile_definitions(render_tests PRIVATE OROGEN_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
                                                OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS render)

# Failure injection (OROGEN_TEST_FAIL_AT / render::faultinject): every creation point of start-up, the
# offscreen target, the terrain renderer and pipelines, and a whole headless render fails once in turn; each
# must report one error line and leave zero validation messages. Its own process: it makes many Contexts.
add_executable(render_fault_tests fault_test.cpp render_test_util.cpp)
target_link_libraries(render_fault_tests PRIVATE orogen_render orogen_io GTest::gtest GTest::gtest_main)
target_include_directories(render_fault_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
orogen_project_target(render_fault_tests)
target_compile_definitions(render_fault_tests PRIVATE OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
gtest_discover_tests(render_fault_tests TEST_PREFIX render. DISCOVERY_TIMEOUT 120 PROPERTIES LABELS render)

# The window path: GLFW + swapchain under a virtual X server.
find_package(glfw3 QUIET)
find_program(OROGEN_XVFB_RUN xvfb-run)
if(glfw3_FOUND AND OROGEN_XVFB_RUN)
  add_executable(swapchain_smoke swapchain_smoke.cpp render_test_util.cpp)
  target_link_libraries(swapchain_smoke PRIVATE orogen_render orogen_io glfw GTest::gtest)
  target_include_directories(swapchain_smoke PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(swapchain_smoke PRIVATE OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
  orogen_project_target(swapchain_smoke)
  add_test(NAME render.swapchain_smoke COMMAND ${OROGEN_XVFB_RUN} -a $<TARGET_FILE:swapchain_smoke>)
  set_tests_properties(render.swapchain_smoke PROPERTIES LABELS render ENVIRONMENT "${OROGEN_RENDER_TEST_ENV}")
  # Transfer-capable swapchain images (the editor's blit + overlay pass + readback), resize, 0x0.
  add_executable(swapchain_transfer_smoke swapchain_transfer_smoke.cpp render_test_util.cpp)
  target_link_libraries(swapchain_transfer_smoke PRIVATE orogen_render orogen_io glfw GTest::gtest)
  target_include_directories(swapchain_transfer_smoke PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(swapchain_transfer_smoke PRIVATE OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
  orogen_project_target(swapchain_transfer_smoke)
  add_test(NAME render.swapchain_transfer_smoke COMMAND ${OROGEN_XVFB_RUN} -a $<TARGET_FILE:swapchain_transfer_smoke>)
  set_tests_properties(render.swapchain_transfer_smoke PROPERTIES LABELS render ENVIRONMENT "${OROGEN_RENDER_TEST_ENV}")
  # Failure injection on the window path: windowed Context, transfer Swapchain and a frame, every creation
  # point in turn (one error line, zero validation messages each).
  add_executable(swapchain_fault_smoke swapchain_fault_smoke.cpp render_test_util.cpp)
  target_link_libraries(swapchain_fault_smoke PRIVATE orogen_render orogen_io glfw GTest::gtest)
  target_include_directories(swapchain_fault_smoke PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(swapchain_fault_smoke PRIVATE OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
  orogen_project_target(swapchain_fault_smoke)
  add_test(NAME render.swapchain_fault_smoke COMMAND ${OROGEN_XVFB_RUN} -a $<TARGET_FILE:swapchain_fault_smoke>)
  set_tests_properties(render.swapchain_fault_smoke PROPERTIES LABELS render ENVIRONMENT "${OROGEN_RENDER_TEST_ENV}")
endif()

# CLI: `orogen render` honours --size and --width/--height exactly; no Vulkan driver -> exit 1 + install hint.
if(TARGET orogen)
  add_test(NAME render.cli_sizes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_sizes.sh $<TARGET_FILE:orogen>
                                          ${CMAKE_CURRENT_BINARY_DIR}/cli)
  add_test(NAME render.cli_no_driver
           COMMAND ${CMAKE_COMMAND} -E env VK_ICD_FILENAMES=/nonexistent.json XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg
                   ${OROGEN_EXPECT} 1 "^error: no Vulkan driver found: install the Debian package mesa-vulkan-drivers"
                   -- $<TARGET_FILE:orogen> render --size 33 -o ${CMAKE_CURRENT_BINARY_DIR}/no-driver.png)
  # View flags are checked against the view field table, with the ranges the project file and the panel use.
  add_test(NAME render.cli_bad_shading
           COMMAND ${OROGEN_EXPECT} 2 "^error: --shading \"shiny\": must be one of: slope, height, normals, flat$" --lines 1
                   -- $<TARGET_FILE:orogen> render --size 33 --shading shiny -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
  add_test(NAME render.cli_bad_exaggeration
           COMMAND ${OROGEN_EXPECT} 2 "^error: --exaggeration \"160\": must be a number between 0 and 100$" --lines 1
                   -- $<TARGET_FILE:orogen> render --size 33 --exaggeration 160 -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
  add_test(NAME render.cli_bad_view
           COMMAND ${OROGEN_EXPECT} 2 "^error: --view sun.elevation: \"95\": must be a number between -90 and 90$" --lines 1
                   -- $<TARGET_FILE:orogen> render --size 33 --view sun.elevation=95 -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
  add_test(NAME render.cli_unknown_view
           COMMAND ${OROGEN_EXPECT} 2 "^error: --view glow=1: expected GROUP.KEY=VALUE with GROUP.KEY one of: camera.target-x, .*sun.elevation" --lines 1
                   -- $<TARGET_FILE:orogen> render --size 33 --view glow=1 -o ${CMAKE_CURRENT_BINARY_DIR}/x.png)
  add_test(NAME render.cli_needs_output
           COMMAND ${OROGEN_EXPECT} 2 "^error: -o SHOT.png is required$" --lines 1 -- $<TARGET_FILE:orogen> render)
  # A Vulkan failure at any creation point of `orogen render --validate`: exit 1, one "error: ..." line, no
  # validation message (nothing leaked), for every point until the run succeeds; also by step name.
  add_test(NAME render.cli_fail_at COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_fail_at.sh $<TARGET_FILE:orogen>
                                            ${CMAKE_CURRENT_BINARY_DIR}/cli-fail)
  # A render that fails leaves the --heightmap file of an earlier run as it was (io::WriteBatch).
  add_test(NAME render.cli_failed_render_keeps_files COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_failed_render_keeps_files.sh
                                                             $<TARGET_FILE:orogen> ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(render.cli_failed_render_keeps_files PROPERTIES PASS_REGULAR_EXPRESSION "^ok")
  set_tests_properties(render.cli_sizes render.cli_no_driver render.cli_bad_shading render.cli_bad_exaggeration
                       render.cli_bad_view render.cli_unknown_view render.cli_needs_output render.cli_fail_at
                       render.cli_failed_render_keeps_files
                       PROPERTIES LABELS "render;cli" ENVIRONMENT "${OROGEN_RENDER_TEST_ENV}")
endif()

# The editor's 3D view (Viewport3D, orogen_ui) headless: progressive pictures, retexturing, partial redraws.
if(TARGET orogen_ui)
  add_executable(viewport_tests viewport_test.cpp render_test_util.cpp)
  target_link_libraries(viewport_tests PRIVATE orogen_ui orogen_render orogen_io GTest::gtest GTest::gtest_main)
  target_include_directories(viewport_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  orogen_project_target(viewport_tests)
  target_compile_definitions(viewport_tests PRIVATE OROGEN_TEST_XDG_DIR="${CMAKE_CURRENT_BINARY_DIR}/xdg")
  gtest_discover_tests(viewport_tests TEST_PREFIX render. DISCOVERY_TIMEOUT 120 PROPERTIES LABELS render)
endif()
