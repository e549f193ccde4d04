# SPDX-License-Identifier: MIT
# The rotviz executable: subcommands, flags, scene files, exit codes. Never calls GL.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of a hash library (rotviz/app/golden/pixel_hash.cpp)

# The two parsers of untrusted text, toml++ (scene files) and tinyobjloader (meshes), are Debian
# shared libraries. The sanitizer and fuzz builds (CMakePresets.json: asan, fuzz) compile the same
# Debian headers into rotviz instead, so that ASan, UBSan and libFuzzer's coverage see inside them.
option(ROTVIZ_PARSERS_FROM_HEADERS "Compile toml++ and tinyobjloader from their headers (sanitizer builds)" OFF)
add_library(rotviz_parsers INTERFACE)
if(ROTVIZ_PARSERS_FROM_HEADERS)
  set(ROTVIZ_TINYOBJ_IMPL ${CMAKE_CURRENT_BINARY_DIR}/tinyobjloader_impl.cpp)
  file(WRITE ${ROTVIZ_TINYOBJ_IMPL}.in "#define TINYOBJLOADER_IMPLEMENTATION\n#include <tiny_obj_loader.h>\n")
  configure_file(${ROTVIZ_TINYOBJ_IMPL}.in ${ROTVIZ_TINYOBJ_IMPL} COPYONLY)  # rewritten only when it changes
  set_source_files_properties(${ROTVIZ_TINYOBJ_IMPL} PROPERTIES COMPILE_OPTIONS -w)  # third-party code
  # WORKAROUND(toml++ 3.3.0): toml++'s internal assertions stay off, as in Debian's libtomlplusplus: 3.3.0's parse_key()
  # precondition fails on a table header such as `[#` (found by fuzz_scene; marzer/tomlplusplus
  # PR #301, fixed after 3.3.0), where the released parser reports a clean parse error.
  # TOML_ASSERT(x) becomes (void)(x): evaluated as a debug build would, never aborting.
  target_compile_definitions(rotviz_parsers INTERFACE TOML_HEADER_ONLY=1 "TOML_ASSERT=(void)")
else()
  target_link_libraries(rotviz_parsers INTERFACE tomlplusplus::tomlplusplus tinyobjloader::tinyobjloader)
endif()

# The explorer's page embedded at build time (rotviz/app/explore/embed_page.cmake): no file at run time.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # `rotviz explore`'s server (Debian: libcpp-httplib-dev)
set(ROTVIZ_EXPLORE_PAGE_CPP ${CMAKE_CURRENT_BINARY_DIR}/explore_page_embedded.cpp)
add_custom_command(
  OUTPUT ${ROTVIZ_EXPLORE_PAGE_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_EXPLORE_PAGE_CPP} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/explore/page.html
          -P ${CMAKE_CURRENT_SOURCE_DIR}/explore/embed_page.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/explore/page.html ${CMAKE_CURRENT_SOURCE_DIR}/explore/embed_page.cmake
  COMMENT "Embedding the explorer page"
  VERBATIM)

# One static library per folder (docs/layout.md). Each links only the folders its includes may
# name, so the rules between the folders are facts of the link graph, and
# tests/render/include_rules.sh checks the same on the includes.
function(rotviz_app_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC} PRIVATE rotviz_warnings ${ARG_PRIVATE})
endfunction()

# base/: errors, limits, number parsing, output paths, stale temp files, the child-process runner.
rotviz_app_library(rotviz_app_base
  SOURCES base/number_parsing.cpp base/output_target.cpp base/child_process.cpp base/folder_swap.cpp base/limits.cpp
          base/stale_temp_files.cpp
  PUBLIC rotviz_figure)
# cli/: the command registry, conventions, help and man page, the two-program split.
rotviz_app_library(rotviz_app_cli
  SOURCES cli/conventions.cpp cli/reference.cpp cli/drawing_program.cpp cli/process_memory.cpp
          cli/shader_cache.cpp
  PUBLIC rotviz_app_base CLI11::CLI11 PRIVATE rotviz_version)
# scene/: the validated input. Never the backends: scene files are read by programs without GL.
rotviz_app_library(rotviz_app_scene
  SOURCES scene/scene.cpp scene/reader.cpp scene/toml_guard.cpp scene/mesh_file.cpp
          scene/animation.cpp scene/point_scale.cpp scene/toml_writer.cpp ${ROTVIZ_TINYOBJ_IMPL}
  PUBLIC rotviz_app_base rotviz_figure
  PRIVATE rotviz_parsers)
# flags/: flag groups that several commands share.
rotviz_app_library(rotviz_app_flags
  SOURCES flags/rotation.cpp flags/figure.cpp flags/recorded.cpp
  PUBLIC rotviz_app_scene rotviz_app_base CLI11::CLI11)
# output/: a figure to bytes or files — the only folder that links the backends.
rotviz_app_library(rotviz_app_output
  SOURCES output/figure_request.cpp output/write_figure.cpp output/frame_writer.cpp output/vector_output.cpp
          output/format.cpp output/gl_session.cpp output/frame_pipeline.cpp output/layout_json.cpp
          output/recorded_scene.cpp output/provenance.cpp
  PUBLIC rotviz_app_flags rotviz_app_scene rotviz_app_base rotviz_gl rotviz_vector
  PRIVATE rotviz_version nlohmann_json::nlohmann_json)

# One folder per command family; never each other (explore may use analyze's JSON).
rotviz_app_library(rotviz_app_analyze
  SOURCES analyze/command.cpp analyze/json.cpp analyze/text.cpp
  PUBLIC rotviz_app_cli rotviz_app_flags PRIVATE nlohmann_json::nlohmann_json)
rotviz_app_library(rotviz_app_figures
  SOURCES figures/render_command.cpp figures/animate_command.cpp figures/scene_command.cpp figures/video.cpp
          figures/scene_remake.cpp figures/input_digest.cpp
  PUBLIC rotviz_app_output rotviz_app_cli
  PRIVATE rotviz_version rotviz_parsers nlohmann_json::nlohmann_json)
rotviz_app_library(rotviz_app_golden
  SOURCES golden/diff_command.cpp golden/folder_diff.cpp golden/folder_diff_command.cpp golden/command.cpp
          golden/report.cpp golden/junit.cpp golden/hash_library.cpp golden/pixel_hash.cpp
          golden/manifest_compare.cpp golden/machine_kind.cpp golden/determinism.cpp golden/tolerance_flags.cpp
  PUBLIC rotviz_app_cli rotviz_app_scene rotviz_image
  PRIVATE rotviz_version rotviz_parsers nlohmann_json::nlohmann_json OpenSSL::Crypto)
rotviz_app_library(rotviz_app_explore
  SOURCES explore/command.cpp explore/server.cpp explore/state.cpp explore/frame.cpp
          explore/export.cpp explore/request_guard.cpp explore/header_deadline.cpp
          explore/render_queue.cpp explore/frame_cache.cpp explore/connection_guard.cpp explore/pipelined_server.cpp
          explore/routes.cpp ${ROTVIZ_EXPLORE_PAGE_CPP}
  PUBLIC rotviz_app_output rotviz_app_analyze rotviz_app_cli PkgConfig::CPP_HTTPLIB
  PRIVATE rotviz_parsers nlohmann_json::nlohmann_json)

# Every command of rotviz-draw, for the program, the fuzz targets and the tests. The GL renderer
# strings of a hash library's machine kind (machine_kind_gl.cpp, beside the light program's
# stand-in machine_kind_no_gl.cpp) are compiled into each of them: golden/ declares them, and
# only a program that links output/ may define them with a GL context.
add_library(rotviz_app_lib INTERFACE)
target_link_libraries(rotviz_app_lib INTERFACE rotviz_app_figures rotviz_app_golden rotviz_app_explore
  rotviz_app_analyze)
target_sources(rotviz_app_lib INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/machine_kind_gl.cpp)

# Two programs from one main.cpp (rotviz/app/cli/drawing_program.hpp): rotviz-draw holds every
# command; rotviz holds those that do not draw and execs rotviz-draw for the rest. rotviz links
# analyze/ and golden/ only, which reach neither output/ nor a backend (checked at the end of this
# file), and --as-needed keeps libOSMesa (and with it libLLVM) out of its dependencies.
include(GNUInstallDirs)
set(ROTVIZ_DRAW_DIR lib/rotviz CACHE STRING "Where rotviz-draw is installed, relative to the prefix")
file(RELATIVE_PATH ROTVIZ_DRAW_RELATIVE /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${ROTVIZ_DRAW_DIR}/rotviz-draw)
add_executable(rotviz_draw main.cpp)
set_target_properties(rotviz_draw PROPERTIES OUTPUT_NAME rotviz-draw
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${ROTVIZ_DRAW_DIR})  # = app/${ROTVIZ_DRAW_RELATIVE}, as installed
target_compile_definitions(rotviz_draw PRIVATE ROTVIZ_DRAWING=1)
target_link_libraries(rotviz_draw PRIVATE rotviz_app_lib rotviz_version rotviz_warnings CLI11::CLI11)

# The light program links no output/ and no backend: machine_kind_no_gl.cpp stands in for the GL
# renderer strings, and pixel_hash_no_crypto.cpp, defined first, keeps pixel_hash.cpp (and with
# it libcrypto) out of the archive's members that get pulled in.
add_executable(rotviz main.cpp machine_kind_no_gl.cpp pixel_hash_no_crypto.cpp)
target_compile_definitions(rotviz PRIVATE ROTVIZ_DRAWING=0)
set_property(SOURCE cli/drawing_program.cpp APPEND PROPERTY COMPILE_DEFINITIONS ROTVIZ_DRAW_RELATIVE="${ROTVIZ_DRAW_RELATIVE}")
target_link_options(rotviz PRIVATE -Wl,--as-needed)
# libstdc++ linked in: binding its ~1 800 symbols at every start was most of what remained of
# `rotviz analyze`'s start-up (bench/analyze_startup.sh: 3.2 M instructions → 1.3 M). Only this
# small program; rotviz-draw shares libstdc++ with libLLVM and stays dynamic. Not under the
# sanitizers, whose runtimes expect the shared one.
if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  target_link_options(rotviz PRIVATE -static-libstdc++ -static-libgcc)
endif()
target_link_libraries(rotviz PRIVATE rotviz_app_analyze rotviz_app_golden rotviz_version rotviz_warnings CLI11::CLI11)
add_dependencies(rotviz rotviz_draw)  # building rotviz builds the program it hands drawing to

# The light program loads no GL as a fact of the link graph: nothing it links reaches output/ or
# a backend, checked here on every configure (a new link that would pull one in fails at once).
function(rotviz_links_reached target out)
  set(seen "")
  set(queue ${target})
  while(queue)
    list(POP_FRONT queue t)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
    if(NOT TARGET "${t}" OR "${t}" IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(libs ${t} LINK_LIBRARIES)
    get_target_property(interface ${t} INTERFACE_LINK_LIBRARIES)
    foreach(lib IN LISTS libs interface)
      if(lib)
        list(APPEND queue "${lib}")
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()
rotviz_links_reached(rotviz light_links)
foreach(heavy IN ITEMS rotviz_app_output rotviz_gl rotviz_vector)
  if(heavy IN_LIST light_links)
    message(FATAL_ERROR "the light program rotviz reaches ${heavy} through what it links (${light_links}): "
                        "it must load no GL; link that library from rotviz_draw only")
  endif()
endforeach()
