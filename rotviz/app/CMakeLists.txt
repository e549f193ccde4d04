# SPDX-License-Identifier: MIT
# The rotviz executable: subcommands, flags, scene files, exit codes. Never calls GL.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of a hash library (rotviz/app/pixel_hash.cpp)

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
  COMMAND ${CMAKE_COMMAND} -DOUT=${ROTVIZ_EXPLORE_PAGE_CPP} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/explore/explore_page.html
          -P ${CMAKE_CURRENT_SOURCE_DIR}/explore/embed_page.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/explore/explore_page.html ${CMAKE_CURRENT_SOURCE_DIR}/explore/embed_page.cmake
  COMMENT "Embedding the explorer page"
  VERBATIM)

# Everything but main(): the executable and the fuzz targets (fuzz/) link the same code.
add_library(rotviz_app_lib STATIC
  base/number_parsing.cpp
  flags/rotation_flags.cpp
  analyze/analysis_json.cpp
  analyze/analysis_text.cpp
  analyze/analyze_command.cpp
  scene/scene_reader.cpp
  scene/scene.cpp
  scene/toml_guard.cpp
  scene/mesh_file.cpp
  base/output_target.cpp
  cli/shader_cache.cpp
  figures/input_digest.cpp
  flags/figure_flags.cpp
  output/output_format.cpp
  output/vector_output.cpp
  figures/render_command.cpp
  output/layout_json.cpp
  golden/diff_command.cpp
  scene/animation.cpp
  output/frame_pipeline.cpp
  figures/animate_command.cpp
  cli/process_memory.cpp
  cli/drawing_program.cpp
  cli/cli_reference.cpp
  output/still.cpp
  scene/point_scale.cpp
  output/gl_session.cpp
  flags/recorded_flags.cpp
  figures/scene_remake.cpp
  figures/scene_command.cpp
  output/recorded_scene.cpp
  cli/cli_conventions.cpp
  # golden-image workflow (issue 16): `rotviz golden`, folder and hash modes of `rotviz diff`
  golden/tolerance_flags.cpp golden/determinism.cpp golden/machine_kind.cpp output/machine_kind_gl.cpp golden/pixel_hash.cpp golden/hash_library.cpp golden/manifest_compare.cpp
  golden/folder_diff.cpp golden/golden_report.cpp golden/junit.cpp golden/folder_diff_command.cpp base/child_process.cpp golden/golden_command.cpp
  # `rotviz explore` (issue 15): the state, frames, the static export, the HTTP server, the page
  output/figure_output.cpp  # a figure as PNG or vector bytes, for callers that keep out of the backends
  explore/explore_state.cpp explore/explore_frame.cpp explore/explore_export.cpp explore/explore_server.cpp explore/header_deadline.cpp explore/explore_command.cpp
  ${ROTVIZ_EXPLORE_PAGE_CPP}
)
target_include_directories(rotviz_app_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_app_lib
  PUBLIC rotviz_core rotviz_render rotviz_vector
  PRIVATE rotviz_parsers rotviz_version rotviz_warnings CLI11::CLI11 nlohmann_json::nlohmann_json OpenSSL::Crypto PkgConfig::CPP_HTTPLIB)

# Two programs from one main.cpp (rotviz/app/drawing_program.hpp): rotviz-draw holds every
# command; rotviz holds those that do not draw and execs rotviz-draw for the rest. rotviz links
# the same static libraries, but only their non-GL objects are pulled in, and --as-needed keeps
# libOSMesa (and with it libLLVM) out of its dependencies.
include(GNUInstallDirs)
set(ROTVIZ_DRAW_DIR lib/rotviz CACHE STRING "Where rotviz-draw is installed, relative to the prefix")
file(RELATIVE_PATH ROTVIZ_DRAW_RELATIVE /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${ROTVIZ_DRAW_DIR}/rotviz-draw)
add_executable(rotviz_draw main.cpp)
set_target_properties(rotviz_draw PROPERTIES OUTPUT_NAME rotviz-draw
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${ROTVIZ_DRAW_DIR})  # = app/${ROTVIZ_DRAW_RELATIVE}, as installed
target_compile_definitions(rotviz_draw PRIVATE ROTVIZ_DRAWING=1)
target_link_libraries(rotviz_draw PRIVATE rotviz_app_lib rotviz_version rotviz_warnings CLI11::CLI11)

# machine_kind_no_gl.cpp defines gl_renderer_strings() first, so the archive's GL version of it
# (machine_kind_gl.cpp, and with it the OSMesa context) is never pulled into rotviz; likewise
# pixel_hash_no_crypto.cpp keeps pixel_hash.cpp, and with it libcrypto, out.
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
target_link_libraries(rotviz PRIVATE rotviz_app_lib rotviz_version rotviz_warnings CLI11::CLI11)
add_dependencies(rotviz rotviz_draw)  # building rotviz builds the program it hands drawing to
