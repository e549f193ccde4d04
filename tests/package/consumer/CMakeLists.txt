# SPDX-License-Identifier: MIT
# A project of a rotviz user, built against an installed rotviz (tests/package/install_test.sh):
# find_package(rotviz CONFIG) and its targets, as the README shows.
cmake_minimum_required(VERSION 3.25)
project(rotviz_consumer LANGUAGES CXX)
option(WITH_RENDER "Also build the user of rotviz::render" ON)
if(WITH_RENDER)
  find_package(rotviz 0.1 CONFIG REQUIRED COMPONENTS core render)
else()
  find_package(rotviz 0.1 CONFIG REQUIRED COMPONENTS core)
endif()
add_executable(core_user core_user.cpp)
target_link_libraries(core_user PRIVATE rotviz::core)
if(WITH_RENDER)
  add_executable(render_user render_user.cpp)
  target_link_libraries(render_user PRIVATE rotviz::render)
endif()
