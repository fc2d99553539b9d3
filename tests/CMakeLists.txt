# Tests mirror src/: one GoogleTest program per folder, each test case a CTest
# test. Tests that need ../shared/data skip visibly without it, and fail
# instead when SILIMP_REQUIRE_SHARED=1 (as in .ci/run).
include(GoogleTest)

add_library(silimp_test_support STATIC support/test_support.cpp)
target_include_directories(silimp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(silimp_test_support PUBLIC silimp_options silimp_nurbs GTest::gtest)
target_compile_definitions(silimp_test_support PUBLIC
  SILIMP_SHARED_DIR="${SILIMP_SHARED_DIR}"
  SILIMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  SILIMP_BINARY_DIR="${CMAKE_BINARY_DIR}")

function(silimp_test name dir)
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT _src)
    return()
  endif()
  add_executable(${name} ${_src})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_link_libraries(${name} PRIVATE silimp_test_support GTest::gtest_main ${ARGN})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900)
endfunction()

silimp_test(test_core core silimp_core)
silimp_test(test_nurbs nurbs silimp_nurbs silimp_cad)
silimp_test(test_mesh mesh silimp_mesh silimp_io)
silimp_test(test_io io silimp_io silimp_cad)
silimp_test(test_importance importance silimp_importance silimp_io)
silimp_test(test_prepared prepared silimp_prepared)
silimp_test(test_strokes strokes silimp_strokes silimp_io)
silimp_test(test_render render silimp_render silimp_io silimp_outline_check)
silimp_test(test_plotter plotter silimp_plotter silimp_io)
silimp_test(test_cli cli silimp_core PkgConfig::FFMPEG PkgConfig::CAIRO PkgConfig::WEBPDEMUX)
if(TARGET test_io)
  add_dependencies(test_io silimp_cad_module)  # loadCad opens it
endif()
if(TARGET test_cli)
  add_dependencies(test_cli silimp silimp_cad_module silimp_image_module silimp_video_module)
  # Stand-ins for stale modules: built for the next ABI version, in a folder
  # that tests/cli/test_module.cpp hands the program as SILIMP_MODULE_DIR.
  foreach(_m cad image)
    add_library(silimp_stale_${_m}_module MODULE cli/modules/stale_module.cpp)
    target_link_libraries(silimp_stale_${_m}_module PRIVATE silimp_nurbs)
    target_compile_definitions(silimp_stale_${_m}_module PRIVATE SILIMP_STALE_${_m})
    set_target_properties(silimp_stale_${_m}_module PROPERTIES OUTPUT_NAME silimp_${_m}
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/stale_modules CXX_VISIBILITY_PRESET hidden)
    add_dependencies(test_cli silimp_stale_${_m}_module)
  endforeach()
endif()
if(TARGET test_plotter)
  # The plot files are read with the render tests' XML reader and rasterisers.
  target_sources(test_plotter PRIVATE render/xml_check.cpp render/render_files.cpp)
  add_dependencies(test_plotter silimp silimp_cad_module)
endif()

# The installed package, used from outside (tests/package/install_and_use.cmake):
# the example is built with the sanitizers the library has, and the Python
# part runs when the module is built.
set(_package_flags "")
if(SILIMP_SANITIZE)
  set(_package_flags "-fsanitize=${SILIMP_SANITIZE}")
endif()
set(_package_python "")
if(SILIMP_PYTHON)
  set(_package_python ${SILIMP_PYTHON_EXECUTABLE})
endif()
add_test(NAME Package.InstallAndUse COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
  -DSOURCE=${CMAKE_SOURCE_DIR} -DWORK=${CMAKE_BINARY_DIR}/tests/package
  "-DFLAGS=${_package_flags}" "-DPYTHON=${_package_python}"
  -P ${CMAKE_CURRENT_SOURCE_DIR}/package/install_and_use.cmake)
set_tests_properties(Package.InstallAndUse PROPERTIES TIMEOUT 900)
silimp_test(test_api api silimp::silimp silimp_occt)
if(TARGET test_api)
  add_dependencies(test_api silimp silimp_cad_module)  # the program, and the module that reads STEP
endif()

# The Python module's tests (pytest), one test per file, against the build
# tree's module; occt_probe is their OCCT reference for the evaluator.
if(SILIMP_PYTHON)
  add_executable(occt_probe python/occt_probe.cpp)
  target_link_libraries(occt_probe PRIVATE silimp_options silimp_occt)
  set_target_properties(occt_probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  file(GLOB _pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(_t ${_pytests})
    get_filename_component(_name ${_t} NAME_WE)
    add_test(NAME Python.${_name} COMMAND ${SILIMP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${_t})
    set_tests_properties(Python.${_name} PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SILIMP_SOURCE_DIR=${CMAKE_SOURCE_DIR};SILIMP_BINARY_DIR=${CMAKE_BINARY_DIR};SILIMP_SHARED_DIR=${SILIMP_SHARED_DIR}")
  endforeach()
endif()
