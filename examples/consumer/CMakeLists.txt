# SPDX-License-Identifier: MIT
# A program of your own that reads a scene file and draws it with the installed rotviz library
# (Debian: librotviz-dev):
#   cp -r /usr/share/doc/rotviz/examples/consumer . && cd consumer
#   cmake -S . -B build && cmake --build build
#   ./build/figure /usr/share/rotviz/assets/scenes/rodrigues.toml
# writes rodrigues.png and rodrigues.svg (the figure with its labels and panel) at 960×540.
cmake_minimum_required(VERSION 3.25)
project(rotviz_consumer_example LANGUAGES CXX)
find_package(rotviz 0.1 CONFIG REQUIRED COMPONENTS core render scene)
add_executable(figure figure.cpp)
target_compile_features(figure PRIVATE cxx_std_20)
target_link_libraries(figure PRIVATE rotviz::scene rotviz::render)
