# The generator of scenes/ (dinner, mask, wine glass): exact NURBS from the
# nurbs constructors, written as STEP/IGES through OCCT and as native JSON.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(scenegen ${_src})
target_link_libraries(scenegen PRIVATE silimp_cad silimp_io)
