cmake_minimum_required(VERSION 3.25)
project(silimp VERSION 0.1.0 LANGUAGES CXX)

# silimp: line-art rendering guided by probabilistic silhouette importance
# (Elber & Cohen). See README.md and docs/.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SILIMP_NATIVE "Optimise for the building machine's CPU (-march=native)" ON)
option(SILIMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SILIMP_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(SILIMP_PYTHON "Build the Python module (pybind11; python/)" ON)
# Debian's Python, whose numpy, pytest and Dask the module and its tests use
# (another python3 may come first on PATH).
set(SILIMP_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
option(SILIMP_FUZZ "Build the fuzz harnesses as libFuzzer programs (clang; scripts/fuzz.sh)" OFF)
set(SILIMP_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder with the shared third-party data (tests skip what needs it when absent)")

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(SilimpCompiler)
include(SilimpDependencies)

add_subdirectory(src)
add_subdirectory(apps/silimp)
add_subdirectory(tools)
if(SILIMP_PYTHON)
  add_subdirectory(python)
endif()
include(SilimpInstall)
if(SILIMP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SILIMP_BUILD_TESTS OR SILIMP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SILIMP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
