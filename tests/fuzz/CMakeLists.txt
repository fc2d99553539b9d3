# Fuzz harnesses, one per reader (plus an end-to-end render). With
# SILIMP_FUZZ (clang) each is a libFuzzer program, fuzz_NAME
# (scripts/fuzz.sh); otherwise each is a replay program that CTest runs over
# the kept inputs in corpus/NAME (seeds and every finding).
add_library(silimp_fuzz_support STATIC fuzz_support.cpp)
target_include_directories(silimp_fuzz_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(silimp_fuzz_support PUBLIC silimp_options silimp_mesh silimp_nurbs)

function(silimp_fuzz name)
  if(SILIMP_FUZZ)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    set(_target fuzz_${name})
  else()
    add_executable(replay_${name} fuzz_${name}.cpp replay_main.cpp)
    set_target_properties(replay_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    add_test(NAME Fuzz.replay.${name} COMMAND replay_${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${SILIMP_FUZZ_REPLAY_${name}})
    set_tests_properties(Fuzz.replay.${name} PROPERTIES TIMEOUT 300)
    set(_target replay_${name})
  endif()
  target_link_libraries(${_target} PRIVATE silimp_fuzz_support ${ARGN})
endfunction()

# Besides corpus/NAME, the project's own scene files are replayed.
set(SILIMP_FUZZ_REPLAY_cad ${CMAKE_SOURCE_DIR}/scenes/dinner/dinner.igs ${CMAKE_SOURCE_DIR}/scenes/mask/mask.step)
set(SILIMP_FUZZ_REPLAY_surface_json ${CMAKE_SOURCE_DIR}/scenes/wineglass/wineglass.surfaces.json)

silimp_fuzz(scene_json silimp_io)
silimp_fuzz(surface_json silimp_io)
silimp_fuzz(irit silimp_io)
silimp_fuzz(teapot silimp_io)
silimp_fuzz(face_lines silimp_io)
silimp_fuzz(mesh silimp_io)
silimp_fuzz(cad silimp_cad)
silimp_fuzz(render silimp_render silimp_io)
