# Builds the minimal plug-in against an installed pcphong (find_package(pcphong): the header only).
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<pcphong's prefix> && cmake --build build
#   pcphong compare --renderer build/flat_colour.so spheres
cmake_minimum_required(VERSION 3.25)
project(flat_colour_plugin LANGUAGES C)
find_package(pcphong 0.1 REQUIRED)
add_library(flat_colour MODULE flat_colour_plugin.c)
target_link_libraries(flat_colour PRIVATE pcphong::plugin m)
set_target_properties(flat_colour PROPERTIES PREFIX "" C_VISIBILITY_PRESET hidden)
