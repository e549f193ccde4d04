# SPDX-License-Identifier: MIT
cmake_minimum_required(VERSION 3.25)
project(rotviz VERSION 0.1.0 DESCRIPTION "Educational visual explorer of 3D rotations" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ROTVIZ_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ROTVIZ_BUILD_BENCH "Build the Google Benchmark targets" ON)
option(ROTVIZ_BUILD_PYTHON "Build the Python module (python/) when pybind11 is found" ON)
option(ROTVIZ_BUILD_FUZZ "Build the libFuzzer targets of fuzz/ (clang; the fuzz preset)" OFF)
option(ROTVIZ_CORE_ONLY "Configure the mathematics alone (rotviz_core, its tests and benchmark): Eigen is the only dependency" OFF)
option(ROTVIZ_PACKAGE_TESTS "Test the install, the CMake package, the man page, the completion and the README's examples (tests/package/)" ON)

# Libraries, the CMake package and the .pc files go to Debian's multiarch folder
# (lib/x86_64-linux-gnu) under any prefix, not only /usr as GNUInstallDirs decides: pkg-config
# and find_package search it under /usr/local too, and the .deb's .pc files belong there.
# (A build folder configured before this rule, holding GNUInstallDirs' "lib", is moved over once.)
if(CMAKE_LIBRARY_ARCHITECTURE AND (NOT DEFINED CACHE{CMAKE_INSTALL_LIBDIR} OR
                                   (CMAKE_INSTALL_LIBDIR STREQUAL "lib" AND NOT ROTVIZ_MULTIARCH_LIBDIR)))
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE} CACHE PATH "Object code libraries (LIBDIR)" FORCE)
endif()
set(ROTVIZ_MULTIARCH_LIBDIR ON CACHE INTERNAL "CMAKE_INSTALL_LIBDIR's default was chosen (then it is the user's)")

# Every dependency is a Debian 12 package (scripts/install-deps.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(NOT ROTVIZ_CORE_ONLY)
  find_package(PkgConfig REQUIRED)
endif()

# Warnings for the project's own targets only (not for third-party headers).
add_library(rotviz_warnings INTERFACE)
target_compile_options(rotviz_warnings INTERFACE -Wall -Wextra -Wpedantic)

# The version string, generated once for every target that prints or records it.
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/rotviz/version.hpp @ONLY)
add_library(rotviz_version INTERFACE)
target_include_directories(rotviz_version INTERFACE ${PROJECT_BINARY_DIR}/generated)

# The three rooms live under rotviz/ so that the repository includes by the installed path
# (#include "rotviz/core/cayley.hpp"); their build folders keep the short names.
add_subdirectory(rotviz/core core)
if(NOT ROTVIZ_CORE_ONLY)  # core only: no OSMesa, ImGui, CLI11, toml++, fonts
  add_subdirectory(rotviz/render render)
  add_subdirectory(rotviz/app app)
  add_subdirectory(rotviz/scene scene)  # the installed scene-file API, over app/scene
  if(ROTVIZ_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
endif()
include(cmake/install.cmake)
include(cmake/package_deb.cmake)

if(ROTVIZ_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

if(ROTVIZ_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

if(ROTVIZ_BUILD_FUZZ AND NOT ROTVIZ_CORE_ONLY)
  add_subdirectory(fuzz)
endif()
