# SPDX-License-Identifier: MIT
# The rotviz executable: subcommands, flags, scene files, exit codes. Never calls GL.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(tinyobjloader REQUIRED)

# The two parsers of untrusted text, toml++ (scene files) and tinyobjloader (meshes), are Debian
# shared libraries. The sanitizer and fuzz builds (CMakePresets.json: asan, fuzz) compile the same
# Debian headers into rotviz instead, so that ASan, UBSan and libFuzzer's coverage see inside them.
option(ROTVIZ_PARSERS_FROM_HEADERS "Compile toml++ and tinyobjloader from their headers (sanitizer builds)" OFF)
add_library(rotviz_parsers INTERFACE)
if(ROTVIZ_PARSERS_FROM_HEADERS)
  set(ROTVIZ_TINYOBJ_IMPL ${CMAKE_CURRENT_BINARY_DIR}/tinyobjloader_impl.cpp)
  file(WRITE ${ROTVIZ_TINYOBJ_IMPL}.in "#define TINYOBJLOADER_IMPLEMENTATION\n#include <tiny_obj_loader.h>\n")
  configure_file(${ROTVIZ_TINYOBJ_IMPL}.in ${ROTVIZ_TINYOBJ_IMPL} COPYONLY)  # rewritten only when it changes
  target_sources(rotviz_parsers INTERFACE ${ROTVIZ_TINYOBJ_IMPL})
  set_source_files_properties(${ROTVIZ_TINYOBJ_IMPL} PROPERTIES COMPILE_OPTIONS -w)  # third-party code
  # toml++'s internal assertions stay off, as in Debian's libtomlplusplus: 3.3.0's parse_key()
  # precondition fails on a table header such as `[#` (found by fuzz_scene; marzer/tomlplusplus
  # PR #301, fixed after 3.3.0), where the released parser reports a clean parse error.
  # TOML_ASSERT(x) becomes (void)(x): evaluated as a debug build would, never aborting.
  target_compile_definitions(rotviz_parsers INTERFACE TOML_HEADER_ONLY=1 "TOML_ASSERT=(void)")
else()
  target_link_libraries(rotviz_parsers INTERFACE tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader)
endif()

# The explorer's page embedded at build time (rotviz/app/embed_page.cmake): no file at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # `rotviz explore`'s server (Debian: libcpp-httplib-dev)
set(ROTVIZ_EXPLORE_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/explore_page_embedded.cpp)
add_custom_command(
  OUTPUT ${ROTVIZ_EXPLORE_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_EXPLORE_PAGE_CPP} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/explore_page.html
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/explore_page.html ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the explorer page"
  VERBATIM)

# Everything but main(): the executable and the fuzz targets (fuzz/) link the same code.
add_library(rotviz_app_lib STATIC
  number_parsing.cpp
  rotation_flags.cpp
  analysis_json.cpp
  analysis_text.cpp
  analyze_command.cpp
  scene_reader.cpp
  scene.cpp
  toml_guard.cpp
  mesh_file.cpp
  figure_flags.cpp
  render_command.cpp
  diff_command.cpp
  animation.cpp
  frame_pipeline.cpp
  animate_command.cpp
  process_memory.cpp
  explore_state.cpp
  explore_frame.cpp
  explore_export.cpp
  explore_server.cpp
  explore_command.cpp
  ${ROTVIZ_EXPLORE_PAGE_CPP}
)
target_include_directories(rotviz_app_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_app_lib
  PUBLIC rotviz_core rotviz_render
  PRIVATE rotviz_parsers rotviz_version rotviz_warnings CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CPP_HTTPLIB)

add_executable(rotviz main.cpp)
target_link_libraries(rotviz PRIVATE rotviz_app_lib rotviz_version rotviz_warnings CLI11::CLI11)
