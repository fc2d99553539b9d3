# Package.InstallAndUse: installs the build into a fresh prefix, moves it
# (an installed silimp must work wherever it is copied), then builds
# examples/api against it with find_package and with pkg-config, and runs
# both and the installed program, which must find its modules and scenes.
# cmake -DBUILD=... -DSOURCE=... -DWORK=... [-DFLAGS=...] -P install_and_use.cmake
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/staged)
file(RENAME ${WORK}/staged ${WORK}/prefix)
set(P ${WORK}/prefix)
foreach(f bin/silimp include/silimp/silimp.hpp share/silimp/scenes/dinner/dinner.step)
  if(NOT EXISTS ${P}/${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE _configs ${P}/*/silimpConfig.cmake)
file(GLOB_RECURSE _pcs ${P}/*/silimp.pc)
if(NOT _configs OR NOT _pcs)
  message(FATAL_ERROR "no silimpConfig.cmake or silimp.pc under ${P}")
endif()

# The installed program, from a folder with no scenes: a STEP file needs the
# OCCT module, builtin:NAME the installed scenes.
set(ENV{SILIMP_MODULE_DIR} "")
set(ENV{SILIMP_SCENES} "")
set(STEP ${P}/share/silimp/scenes/dinner/dinner.step)
execute_process(COMMAND ${P}/bin/silimp render ${STEP} -o ${WORK}/program.svg --width 256 --quiet
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/program.svg)
  message(FATAL_ERROR "installed silimp render failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${P}/bin/silimp compare builtin:wineglass --levels 8,16
  WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "installed silimp compare builtin:wineglass failed (${rc}): ${err}")
endif()

# find_package(silimp)
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/api -B ${WORK}/example -DCMAKE_PREFIX_PATH=${P}
    -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
run(${CMAKE_COMMAND} --build ${WORK}/example)
run(${WORK}/example/draw ${STEP} ${WORK}/cmake-view)
message(STATUS "${out}")
foreach(k 0 1 2)
  file(READ ${WORK}/cmake-view${k}.svg svg)
  if(NOT svg MATCHES "<svg" OR NOT svg MATCHES "<path")
    message(FATAL_ERROR "cmake-view${k}.svg: not a drawing")
  endif()
endforeach()
if(NOT out MATCHES "importance maps: [1-9]")
  message(FATAL_ERROR "the example read no importance maps:\n${out}")
endif()

# Bad input through the library: the program's message and status 2.
execute_process(COMMAND ${WORK}/example/draw ${WORK}/missing.step ${WORK}/x RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "missing.step")
  message(FATAL_ERROR "a missing file gave status ${rc}: ${err}")
endif()

# pkg-config
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${P}/lib/pkgconfig)
run(${PKG_CONFIG} --cflags --libs silimp)
string(STRIP "${out}" pc_flags)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(extra UNIX_COMMAND "${FLAGS}")
find_program(CXX NAMES c++ g++ REQUIRED)
run(${CXX} -std=c++20 ${extra} ${SOURCE}/examples/api/draw.cpp ${pc_flags} -o ${WORK}/draw-pc)
set(ENV{LD_LIBRARY_PATH} ${P}/lib)
run(${WORK}/draw-pc ${STEP} ${WORK}/pc-view)

# The Python module, imported from the prefix: it finds the program beside it.
if(PYTHON)
  set(ENV{PYTHONPATH} ${P}/lib/python3/dist-packages)
  # (lines, not semicolons: CMake would split the argument at them)
  run(${PYTHON} -c "import silimp\nprint(silimp.program())\nsilimp.render(silimp.load('${STEP}'), silimp.Camera(width=64, height=64), '${WORK}/python.svg')")
  string(STRIP "${out}" program)
  file(REAL_PATH ${program} program)
  file(REAL_PATH ${P}/bin/silimp expected)
  if(NOT program STREQUAL expected OR NOT EXISTS ${WORK}/python.svg)
    message(FATAL_ERROR "the installed module found the program at ${program}, not ${expected}")
  endif()
endif()
