# build/orogen_terrain.zip: the Blender add-on, with the compiled orogen module and its stubs in the add-on's
# lib/ so that Blender imports it from the add-on's own folder (docs/python.md, Blender). Without the module target
# the zip holds the add-on alone (it then finds the module through $OROGEN_PYTHONPATH or its preference).
file(GLOB OROGEN_ADDON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/orogen_terrain/*.py)
set(OROGEN_ADDON_ZIP ${PROJECT_BINARY_DIR}/orogen_terrain.zip)
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(module_copy "")
set(module_deps "")
if(TARGET orogen_python)
  set(module_copy COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:orogen_python>
                          $<TARGET_FILE_DIR:orogen_python>/orogen.pyi ${stage}/orogen_terrain/lib/)
  set(module_deps orogen_python)
else()
  message(STATUS "Blender add-on: no orogen Python module to package (OROGEN_WITH_PYTHON off)")
endif()
add_custom_command(
  OUTPUT ${OROGEN_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${stage}/orogen_terrain/lib
  COMMAND ${CMAKE_COMMAND} -E copy ${OROGEN_ADDON_SOURCES} ${stage}/orogen_terrain/
  ${module_copy}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${OROGEN_ADDON_ZIP}
  COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${OROGEN_ADDON_ZIP} --format=zip
          orogen_terrain
  DEPENDS ${OROGEN_ADDON_SOURCES} ${module_deps}
  COMMENT "Packaging the Blender add-on into orogen_terrain.zip"
  VERBATIM)
add_custom_target(orogen_blender_addon ALL DEPENDS ${OROGEN_ADDON_ZIP})
