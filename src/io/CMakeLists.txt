# orogen_io: project files (tinyxml2), heightmap/image import-export (libpng, libtiff, OpenEXR; OpenImageIO
# for other image formats, loaded on first use), mesh export (tinygltf),
# JSON sidecars (nlohmann-json), built-in presets (assets/presets/*.xml compiled into the library).
find_package(PkgConfig REQUIRED)
# Debian's OpenImageIOTargets.cmake lists /usr/include/opencv4 as an include directory and CMake stops when
# libopencv-dev is absent: use the pkg-config file instead (see DESIGN.md).
pkg_check_modules(OpenImageIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(tinyxml2 REQUIRED IMPORTED_TARGET tinyxml2)
pkg_check_modules(libpng REQUIRED IMPORTED_TARGET libpng16)
pkg_check_modules(xxhash REQUIRED IMPORTED_TARGET libxxhash)  # sample hashes (sample_hash.hpp)
# TIFF and EXR heightmaps with the libraries OpenImageIO itself uses, linked directly: a few milliseconds at
# start instead of ~0.5 s to load OpenImageIO's ~250 libraries and initialise it (issue 16).
pkg_check_modules(libtiff REQUIRED IMPORTED_TARGET libtiff-4)
pkg_check_modules(OpenEXR REQUIRED IMPORTED_TARGET OpenEXR)
# Their strips and blocks are compressed in parallel with libdeflate (io/deflate_chunks.hpp).
pkg_check_modules(libdeflate REQUIRED IMPORTED_TARGET libdeflate)
find_package(nlohmann_json REQUIRED)
find_package(TinyGLTF REQUIRED)

# Presets: every assets/presets/*.xml becomes a string in presets_embedded.cpp, so the binary works alone.
file(GLOB OROGEN_PRESET_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/assets/presets/*.xml)
set(OROGEN_PRESETS_CPP ${CMAKE_CURRENT_BINARY_DIR}/gen/presets_embedded.cpp)
add_custom_command(
  OUTPUT ${OROGEN_PRESETS_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${OROGEN_PRESETS_CPP} "-DFILES=${OROGEN_PRESET_FILES}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  DEPENDS ${OROGEN_PRESET_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_presets.cmake
  COMMENT "Embedding presets"
  VERBATIM)

# OpenImageIO lives in a module loaded on first use (io/oiio_plugin.hpp): linked into the executable, its
# ~250 shared libraries cost ~0.35 s at every start. It lands next to the orogen binary.
add_library(orogen_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/oiio/oiio_module.cpp)
target_include_directories(orogen_oiio PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orogen_oiio PRIVATE PkgConfig::OpenImageIO)
set_target_properties(orogen_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
orogen_project_target(orogen_oiio)

# GDAL (GeoTIFF export, DEM import, `orogen stitch`) likewise lives in a module loaded on first use
# (io/gdal_plugin.hpp): its ~200 shared libraries stay out of every start. `orogen` does not link libgdal
# (cli.orogen_does_not_link_gdal checks `ldd orogen`).
pkg_check_modules(gdal REQUIRED IMPORTED_TARGET gdal)
add_library(orogen_gdal MODULE ${CMAKE_CURRENT_SOURCE_DIR}/gdal/gdal_module.cpp)
target_include_directories(orogen_gdal PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(orogen_gdal PRIVATE PkgConfig::gdal)
set_target_properties(orogen_gdal PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} CXX_VISIBILITY_PRESET hidden)
orogen_project_target(orogen_gdal)

file(GLOB OROGEN_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orogen_io STATIC ${OROGEN_IO_SOURCES} ${OROGEN_PRESETS_CPP})
target_link_libraries(orogen_io PUBLIC orogen_core
                      nlohmann_json::nlohmann_json  # the JSON sidecars; the CLI prints --stats with it
                      PRIVATE PkgConfig::tinyxml2 PkgConfig::libpng PkgConfig::libtiff PkgConfig::OpenEXR PkgConfig::libdeflate PkgConfig::xxhash
                              TinyGLTF::TinyGLTF ${CMAKE_DL_LIBS})
add_dependencies(orogen_io orogen_oiio orogen_gdal)
target_compile_definitions(orogen_io PRIVATE OROGEN_OIIO_MODULE_PATH="$<TARGET_FILE:orogen_oiio>"
                                             OROGEN_GDAL_MODULE_PATH="$<TARGET_FILE:orogen_gdal>")
# Presets on disk take precedence over the embedded copies (edit them without rebuilding).
target_compile_definitions(orogen_io PRIVATE OROGEN_SOURCE_PRESET_DIR="${PROJECT_SOURCE_DIR}/assets/presets")
orogen_project_target(orogen_io)

install(TARGETS orogen_oiio orogen_gdal LIBRARY DESTINATION lib/orogen)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/presets/ DESTINATION share/orogen/presets FILES_MATCHING
        PATTERN "*.xml")
