# SPDX-License-Identifier: MIT
# The same goldens as ctest tests, through the rotviz CMake package's RotvizGolden module:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<rotviz prefix> && cmake --build build && ctest --test-dir build
# (before the package is installed: -DCMAKE_MODULE_PATH=<rotviz source>/cmake -DROTVIZ_EXECUTABLE=<rotviz>).
cmake_minimum_required(VERSION 3.25)
project(lecture_figures NONE)
enable_testing()
find_package(rotviz QUIET)  # the installed package includes RotvizGolden
if(NOT COMMAND rotviz_add_golden_test)  # without the installed package: -DCMAKE_MODULE_PATH=<rotviz>/cmake
  include(RotvizGolden)
endif()
rotviz_add_golden_test(half_turn_axis SCENE scenes/half_turn_axis.toml GOLDEN goldens MAX_DELTA 6 MAX_PIXELS 0.5%)
rotviz_add_golden_test(quarter_turn SCENE scenes/quarter_turn.toml GOLDEN goldens MAX_DELTA 6 MAX_PIXELS 0.5% MAX_RMS 2)
