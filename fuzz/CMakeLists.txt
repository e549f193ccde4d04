# SPDX-License-Identifier: MIT
# libFuzzer targets (the fuzz preset; scripts/fuzz.sh runs them). They link the real libraries —
# rotviz_app_lib, rotviz_render — built, like everything in this build, with the flags of the
# preset: -fsanitize=address,undefined,fuzzer-no-link. Only these executables get libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROTVIZ_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset, or -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(CLI11 REQUIRED)

set(ROTVIZ_FUZZ_TARGETS fuzz_rotation_flags fuzz_scene fuzz_obj_mesh fuzz_png)
foreach(target IN LISTS ROTVIZ_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE rotviz_app_lib rotviz_render rotviz_warnings)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_rotation_flags PRIVATE CLI11::CLI11)

# fuzz_font: the label font path (rotviz/render/gl/font.cpp, ImGui's FreeType atlas builder).
pkg_check_modules(FUZZ_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(FUZZ_FREETYPE REQUIRED IMPORTED_TARGET freetype2)
add_executable(fuzz_font fuzz_font.cpp)
target_link_libraries(fuzz_font PRIVATE rotviz_render rotviz_warnings PkgConfig::FUZZ_IMGUI PkgConfig::FUZZ_FREETYPE)
target_link_options(fuzz_font PRIVATE -fsanitize=fuzzer)
