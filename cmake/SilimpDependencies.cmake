# Every dependency comes from Debian 12's packages; the traps are in
# ../shared/notes/DEPENDENCIES.md (broken CMake configs for OpenSubdiv and
# OpenImageIO, OCCT's bare target names and -std flags).
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-pdf cairo-png)

# OpenImageIO: its CMake config needs openimageio-tools and Qt; pkg-config works.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
# FFmpeg 5.1's libraries, for video out (a module: io/video/).
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec>=59 libavformat>=59 libavutil libswscale)

# OpenSubdiv: OpenSubdivConfig.cmake names static libraries Debian does not ship.
find_path(OPENSUBDIV_INCLUDE_DIR opensubdiv/far/topologyRefiner.h REQUIRED)
find_library(OPENSUBDIV_CPU_LIBRARY osdCPU REQUIRED)
add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
set_target_properties(OpenSubdiv::osdCPU PROPERTIES
  IMPORTED_LOCATION "${OPENSUBDIV_CPU_LIBRARY}"
  INTERFACE_INCLUDE_DIRECTORIES "${OPENSUBDIV_INCLUDE_DIR}")

# Assimp reads OBJ, PLY (ASCII, binary, strips), STL and OFF.
find_package(assimp REQUIRED)

# OpenCASCADE 7.6.3: exact version check, so ask for none.
find_package(OpenCASCADE REQUIRED CONFIG COMPONENTS FoundationClasses ModelingData
  ModelingAlgorithms Visualization ApplicationFramework DataExchange)
add_library(silimp_occt INTERFACE)
target_include_directories(silimp_occt SYSTEM INTERFACE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(silimp_occt INTERFACE TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep
  TKGeomAlgo TKTopAlgo TKPrim TKBO TKShHealing TKMesh TKHLR TKXSBase TKSTEP TKIGES
  TKXDESTEP TKXDEIGES TKXCAF TKLCAF TKCAF)

if(SILIMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  # Animated WebP read back in the tests (FFmpeg 5.1 decodes no animated WebP).
  pkg_check_modules(WEBPDEMUX REQUIRED IMPORTED_TARGET libwebpdemux)
endif()
if(SILIMP_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
