# An out-of-tree program built against an installed silimp:
#   cmake -S examples/api -B build-example -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build-example && build-example/draw PREFIX/share/silimp/scenes/dinner/dinner.step out.svg
cmake_minimum_required(VERSION 3.25)
project(silimp_example LANGUAGES CXX)

find_package(silimp 0.1 REQUIRED)
add_executable(draw draw.cpp)
target_link_libraries(draw PRIVATE silimp::silimp)
