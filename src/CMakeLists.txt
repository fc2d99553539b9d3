# One library per folder; dependencies flow one way (docs/architecture.md):
# core <- nurbs <- mesh <- scene <- io, importance <- prepared <- strokes <- render <- plotter.
# Each folder globs its own sources so that adding a file needs no edit here.
function(silimp_library name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(_src)
    add_library(${name} STATIC ${_src})
    target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PUBLIC silimp_options ${ARGN})
  else()  # a layer with headers only (so far)
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} INTERFACE silimp_options ${ARGN})
  endif()
endfunction()

silimp_library(silimp_core core Eigen3::Eigen TBB::tbb ${CMAKE_DL_LIBS})
# Where the modules are: the build tree's lib/, and once installed
# lib/silimp/ as seen from bin/ (cmake/SilimpInstall.cmake).
file(RELATIVE_PATH _module_dir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/silimp)
target_compile_definitions(silimp_core PRIVATE SILIMP_BUILD_MODULE_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
                                               SILIMP_INSTALL_MODULE_DIR="${_module_dir}")
silimp_library(silimp_nurbs nurbs silimp_core)
silimp_library(silimp_mesh mesh silimp_nurbs OpenSubdiv::osdCPU)
silimp_library(silimp_scene scene silimp_mesh)
silimp_library(silimp_io io silimp_scene assimp::assimp nlohmann_json::nlohmann_json)
silimp_library(silimp_importance importance silimp_scene)
silimp_library(silimp_prepared prepared silimp_importance)
silimp_library(silimp_strokes strokes silimp_prepared)
silimp_library(silimp_render render silimp_strokes PkgConfig::CAIRO nlohmann_json::nlohmann_json)
silimp_library(silimp_plotter plotter silimp_render)

# OpenCASCADE readers and writers: compiled once into a static library for
# tests and tools, and into a module that `silimp` opens only when it reads
# a STEP or IGES file (OCCT costs ~0.1 s to load).
silimp_library(silimp_cad io/cad silimp_nurbs silimp_occt)
add_library(silimp_cad_module MODULE io/cad/module/cad_module.cpp)
target_link_libraries(silimp_cad_module PRIVATE silimp_cad)
set_target_properties(silimp_cad_module PROPERTIES OUTPUT_NAME silimp_cad CXX_VISIBILITY_PRESET hidden)

# OpenImageIO (EXR/TIFF/PNG image files): a module, since it loads ~260
# shared libraries (~0.4 s).
add_library(silimp_image_module MODULE io/image/image_module.cpp)
target_link_libraries(silimp_image_module PRIVATE silimp_core PkgConfig::OIIO)
set_target_properties(silimp_image_module PROPERTIES OUTPUT_NAME silimp_image CXX_VISIBILITY_PRESET hidden)

# FFmpeg's libraries (video files): a module, loaded only for a video.
add_library(silimp_video_module MODULE io/video/video_module.cpp)
target_link_libraries(silimp_video_module PRIVATE silimp_core PkgConfig::FFMPEG)
set_target_properties(silimp_video_module PROPERTIES OUTPUT_NAME silimp_video CXX_VISIBILITY_PRESET hidden)

# The public API (include/silimp/, docs/api.md): one shared library that
# exports only it. The layers above are linked in privately, their symbols
# kept out of the library's table, so users see neither Eigen nor OCCT.
file(GLOB _api CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_library(silimp_shared SHARED ${_api})
add_library(silimp::silimp ALIAS silimp_shared)
target_include_directories(silimp_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(silimp_shared PUBLIC cxx_std_20)
target_link_libraries(silimp_shared PRIVATE silimp_render silimp_io)
target_link_options(silimp_shared PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined)
file(RELATIVE_PATH _lib_to_bin ${CMAKE_INSTALL_FULL_LIBDIR} ${CMAKE_INSTALL_FULL_BINDIR})
target_compile_definitions(silimp_shared PRIVATE SILIMP_VERSION="${PROJECT_VERSION}" SILIMP_LIB_TO_BIN="${_lib_to_bin}")
set_target_properties(silimp_shared PROPERTIES OUTPUT_NAME silimp EXPORT_NAME silimp VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
