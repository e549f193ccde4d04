# SPDX-License-Identifier: MIT
# A program of your own that draws with the installed rotviz library (Debian: librotviz-dev):
#   cp -r /usr/share/doc/rotviz/examples/consumer . && cd consumer
#   cmake -S . -B build && cmake --build build && ./build/figure quarter_turn
# writes quarter_turn.png and quarter_turn.svg (the figure with its labels and panel).
cmake_minimum_required(VERSION 3.25)
project(rotviz_consumer_example LANGUAGES CXX)
find_package(rotviz 0.1 CONFIG REQUIRED COMPONENTS core render)
add_executable(figure figure.cpp)
target_compile_features(figure PRIVATE cxx_std_20)
target_link_libraries(figure PRIVATE rotviz::render)
