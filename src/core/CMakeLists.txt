# orogen_core: pure C++ (standard library, oneTBB for threads, Highway for SIMD). No graphics, no files.
file(GLOB_RECURSE OROGEN_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orogen_core STATIC ${OROGEN_CORE_SOURCES})
target_include_directories(orogen_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
# FFTW (Debian libfftw3-dev, in build.sh's PACKAGES): the realism report's power spectrum (analysis/realism.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
target_link_libraries(orogen_core PUBLIC Threads::Threads TBB::tbb PRIVATE hwy::hwy PkgConfig::FFTW3)
orogen_project_target(orogen_core)
