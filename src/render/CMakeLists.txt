# orogen_render: the Vulkan renderer (headless offscreen target and window swapchain). Links orogen_core;
# orogen_core never links Vulkan.
find_package(Vulkan REQUIRED)
find_program(OROGEN_GLSLANG glslangValidator REQUIRED)

# Shaders: GLSL in shaders/ -> SPIR-V as C arrays (glslangValidator --vn) included by terrain_renderer.cpp.
set(OROGEN_SHADER_DIR ${PROJECT_SOURCE_DIR}/shaders)
set(OROGEN_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/gen)
file(GLOB OROGEN_SHADER_INCLUDES CONFIGURE_DEPENDS ${OROGEN_SHADER_DIR}/*.glsl)
set(OROGEN_SHADER_HEADERS)
# name:file[:define]. The *_bary variants draw the wireframe from barycentrics (no fillModeNonSolid).
foreach(spec terrain_vert:terrain.vert terrain_geom:terrain.geom terrain_frag:terrain.frag
             terrain_geom_bary:terrain.geom:OROGEN_BARY_WIREFRAME terrain_frag_bary:terrain.frag:OROGEN_BARY_WIREFRAME
             sky_vert:sky.vert sky_frag:sky.frag)
  string(REPLACE ":" ";" parts ${spec})
  list(GET parts 0 name)
  list(GET parts 1 file)
  set(defs)
  list(LENGTH parts n)
  if(n GREATER 2)
    list(GET parts 2 d)
    set(defs -D${d})
  endif()
  set(out ${OROGEN_SHADER_OUT}/${name}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${OROGEN_SHADER_OUT}
    COMMAND ${OROGEN_GLSLANG} -V --target-env vulkan1.2 --quiet ${defs} --vn ${name}_spv -o ${out}
            ${OROGEN_SHADER_DIR}/${file}
    DEPENDS ${OROGEN_SHADER_DIR}/${file} ${OROGEN_SHADER_INCLUDES}
    COMMENT "glslangValidator ${file} ${defs}")
  list(APPEND OROGEN_SHADER_HEADERS ${out})
endforeach()
add_custom_target(orogen_shaders DEPENDS ${OROGEN_SHADER_HEADERS})

file(GLOB OROGEN_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orogen_render STATIC ${OROGEN_RENDER_SOURCES} ${OROGEN_SHADER_HEADERS})
add_dependencies(orogen_render orogen_shaders)
target_include_directories(orogen_render PUBLIC ${PROJECT_SOURCE_DIR}/src PRIVATE ${OROGEN_SHADER_OUT})
target_compile_definitions(orogen_render PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_link_libraries(orogen_render PUBLIC orogen_core Vulkan::Vulkan)
orogen_project_target(orogen_render)
