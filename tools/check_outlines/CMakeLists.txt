# check-outlines: silimp's outlines of a CAD file against OpenCASCADE's
# hidden-line removal (a library for the outline tests, and the program).
add_library(silimp_outline_check STATIC outline_check.cpp)
target_include_directories(silimp_outline_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(silimp_outline_check PUBLIC silimp_render silimp_cad)
add_executable(check-outlines main.cpp)
target_link_libraries(check-outlines PRIVATE silimp_outline_check silimp_io CLI11::CLI11 nlohmann_json::nlohmann_json)
