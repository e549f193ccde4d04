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
  output_target.cpp
  shader_cache.cpp
  input_digest.cpp
  figure_flags.cpp
  output_format.cpp
  vector_output.cpp
  render_command.cpp
  layout_json.cpp
  diff_command.cpp
  animation.cpp
  frame_pipeline.cpp
  animate_command.cpp
  process_memory.cpp
  drawing_program.cpp
  cli_reference.cpp
  still.cpp
  point_scale.cpp
  gl_session.cpp
  recorded_flags.cpp
  scene_remake.cpp
  scene_command.cpp
  recorded_scene.cpp
  cli_conventions.cpp
  # golden-image workflow (issue 16): `rotviz golden`, folder and hash modes of `rotviz diff`
  tolerance_flags.cpp determinism.cpp machine_kind.cpp machine_kind_gl.cpp pixel_hash.cpp hash_library.cpp manifest_compare.cpp
  folder_diff.cpp golden_report.cpp junit.cpp folder_diff_command.cpp child_process.cpp golden_command.cpp
  # `rotviz explore` (issue 15): the state, frames, the static export, the HTTP server, the page
  figure_output.cpp  # a figure as PNG or vector bytes, for callers that keep out of the backends
  explore_state.cpp explore_frame.cpp explore_export.cpp explore_server.cpp explore_request_guard.cpp header_deadline.cpp explore_command.cpp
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
set_property(SOURCE drawing_program.cpp APPEND PROPERTY COMPILE_DEFINITIONS ROTVIZ_DRAW_RELATIVE="${ROTVIZ_DRAW_RELATIVE}")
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
