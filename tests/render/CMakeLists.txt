# Render tests: headless on lavapipe (pinned), validation on, private XDG_RUNTIME_DIR. Kept small: lavapipe
# on 2 cores is slow. Set OROGEN_TEST_OUTPUT=DIR to keep the pictures.
set(OROGEN_RENDER_TEST_ENV
    "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
    "OROGEN_VALIDATION=1"
    "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg)

add_executable(render_tests render_test.cpp mesh_test.cpp render_test_util.cpp)
target_link_libraries(render_tests PRIVATE orogen_render GTest::gtest GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
orogen_project_target(render_tests)
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 120 PROPERTIES LABELS render
                     ENVIRONMENT "${OROGEN_RENDER_TEST_ENV};OROGEN_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

# The window path: GLFW + swapchain under a virtual X server.
find_package(glfw3 QUIET)
find_program(OROGEN_XVFB_RUN xvfb-run)
if(glfw3_FOUND AND OROGEN_XVFB_RUN)
  add_executable(swapchain_smoke swapchain_smoke.cpp render_test_util.cpp)
  target_link_libraries(swapchain_smoke PRIVATE orogen_render glfw GTest::gtest)
  target_include_directories(swapchain_smoke PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  orogen_project_target(swapchain_smoke)
  add_test(NAME render.swapchain_smoke COMMAND ${OROGEN_XVFB_RUN} -a $<TARGET_FILE:swapchain_smoke>)
  set_tests_properties(render.swapchain_smoke PROPERTIES LABELS render ENVIRONMENT "${OROGEN_RENDER_TEST_ENV}")
endif()
