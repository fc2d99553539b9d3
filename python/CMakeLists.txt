# The Python module `silimp` (docs/python.md): pybind11 over the public
# library. Built into build/python/ so that PYTHONPATH=build/python imports
# it from the build tree; installed into lib/python3/dist-packages/.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE ${SILIMP_PYTHON_EXECUTABLE})
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(silimp_python NO_EXTRAS module.cpp)
target_link_libraries(silimp_python PRIVATE silimp_shared)
set(_pkg ${CMAKE_BINARY_DIR}/python/silimp)
set_target_properties(silimp_python PROPERTIES OUTPUT_NAME _silimp LIBRARY_OUTPUT_DIRECTORY ${_pkg}
  INSTALL_RPATH "$ORIGIN/../../..")
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/silimp/*.py)
foreach(_f ${_py})
  get_filename_component(_name ${_f} NAME)
  configure_file(${_f} ${_pkg}/${_name} COPYONLY)
endforeach()

set(SILIMP_PYTHON_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Where, under the prefix, the Python package is installed")
install(TARGETS silimp_python LIBRARY DESTINATION ${SILIMP_PYTHON_DIR}/silimp)
install(FILES ${_py} DESTINATION ${SILIMP_PYTHON_DIR}/silimp)
