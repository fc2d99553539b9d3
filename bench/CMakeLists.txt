# Google Benchmark programs (built by default, never run as tests): one
# executable per bench/*.cpp, named after the file, in build/bin/.
# A program links what <name>_libs lists, or every silimp layer (and OCCT
# through silimp_cad) when it lists nothing.
set(_bench_default_libs silimp_plotter silimp_io silimp_cad)
set(bench_nurbs_libs silimp_nurbs silimp_occt)

file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  if(DEFINED ${_name}_libs)
    set(_libs ${${_name}_libs})
  else()
    set(_libs ${_bench_default_libs})
  endif()
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE ${_libs} benchmark::benchmark)
endforeach()
