# `cmake --install build --prefix P`: the program in bin/, the modules it
# opens in lib/silimp/, the library and its public headers with an exported
# silimp::silimp target (find_package(silimp)) and a silimp.pc, and the
# builtin scenes in share/silimp/scenes/ (docs/api.md).
include(CMakePackageConfigHelpers)

install(TARGETS silimp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS silimp_cad_module silimp_image_module silimp_video_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/silimp)
install(TARGETS silimp_shared EXPORT silimpTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/silimp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/silimp/scenes)

set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/silimp)
install(EXPORT silimpTargets NAMESPACE silimp:: DESTINATION ${_cmake_dir})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/silimpConfig.cmake.in
  ${CMAKE_BINARY_DIR}/silimpConfig.cmake INSTALL_DESTINATION ${_cmake_dir})
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/silimpConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/silimpConfig.cmake ${CMAKE_BINARY_DIR}/silimpConfigVersion.cmake
  DESTINATION ${_cmake_dir})

# pkg-config: paths relative to the prefix it is found under.
file(RELATIVE_PATH _pc_libdir ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH _pc_includedir ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_FULL_INCLUDEDIR})
configure_file(${CMAKE_CURRENT_LIST_DIR}/silimp.pc.in ${CMAKE_BINARY_DIR}/silimp.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/silimp.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
