# The command-line program: one file per subcommand.
file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(silimp ${_src})
target_link_libraries(silimp PRIVATE silimp_plotter silimp_io CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(silimp PRIVATE SILIMP_VERSION="${PROJECT_VERSION}")
# The modules are opened at run time; build them with the program.
add_dependencies(silimp silimp_cad_module silimp_image_module silimp_video_module)
