# SPDX-License-Identifier: MIT
# RotvizGolden: golden-image tests of rotviz scenes in a user's CMake project, one ctest test each.
#
#   include(RotvizGolden)   # found through the rotviz CMake package, or CMAKE_MODULE_PATH
#   rotviz_add_golden_test(NAME SCENE GOLDEN [MAX_DELTA n] [MAX_PIXELS p%] [MAX_RMS r]
#                          [REPORT dir] [JUNIT file] [HASHES file] [ALLOW_PATH dir...])
#
# registers the test NAME running
#   rotviz golden check SCENE --goldens GOLDEN [--max-delta n] [--max-pixels p%] [--max-rms r] …
# SCENE and GOLDEN are relative to the calling CMakeLists.txt's folder; GOLDEN is the folder of
# goldens (SCENE's golden is GOLDEN/<scene name>.png, or GOLDEN/<scene name>/ for an animation),
# made and refreshed with `rotviz golden update SCENE --goldens GOLDEN`. The test fails (exit 1)
# when a golden differs, is missing or is new; ctest shows rotviz's line per file. It is
# labelled "golden". REPORT and JUNIT are passed on (relative to the build folder).
#
# The rotviz executable: the imported target rotviz::rotviz when the package defines it, else
# the cache variable ROTVIZ_EXECUTABLE, else `rotviz` found on PATH.

include_guard(GLOBAL)

function(_rotviz_golden_executable out)
  if(TARGET rotviz::rotviz)
    set(${out} "$<TARGET_FILE:rotviz::rotviz>" PARENT_SCOPE)
    return()
  endif()
  if(NOT ROTVIZ_EXECUTABLE)
    find_program(ROTVIZ_EXECUTABLE rotviz DOC "the rotviz executable for rotviz_add_golden_test()")
  endif()
  if(NOT ROTVIZ_EXECUTABLE)
    message(FATAL_ERROR "rotviz_add_golden_test: rotviz not found; install it, put it on PATH or set ROTVIZ_EXECUTABLE")
  endif()
  set(${out} "${ROTVIZ_EXECUTABLE}" PARENT_SCOPE)
endfunction()

function(rotviz_add_golden_test name)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "SCENE;GOLDEN;MAX_DELTA;MAX_PIXELS;MAX_RMS;REPORT;JUNIT;HASHES" "ALLOW_PATH")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rotviz_add_golden_test(${name}): unknown arguments: ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if(NOT ARG_SCENE OR NOT ARG_GOLDEN)
    message(FATAL_ERROR "rotviz_add_golden_test(${name}): SCENE and GOLDEN are required")
  endif()
  cmake_path(ABSOLUTE_PATH ARG_SCENE BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE scene)
  cmake_path(ABSOLUTE_PATH ARG_GOLDEN BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE golden)
  if(NOT EXISTS "${scene}")
    message(FATAL_ERROR "rotviz_add_golden_test(${name}): SCENE ${scene} does not exist")
  endif()
  _rotviz_golden_executable(rotviz)
  set(args golden check "${scene}" --goldens "${golden}" -q)
  if(DEFINED ARG_MAX_DELTA)
    list(APPEND args --max-delta "${ARG_MAX_DELTA}")
  endif()
  if(DEFINED ARG_MAX_PIXELS)
    list(APPEND args --max-pixels "${ARG_MAX_PIXELS}")
  endif()
  if(DEFINED ARG_MAX_RMS)
    list(APPEND args --max-rms "${ARG_MAX_RMS}")
  endif()
  if(ARG_HASHES)
    cmake_path(ABSOLUTE_PATH ARG_HASHES BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE hashes)
    list(APPEND args --hashes "${hashes}")
  endif()
  if(ARG_REPORT)
    cmake_path(ABSOLUTE_PATH ARG_REPORT BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" OUTPUT_VARIABLE report)
    list(APPEND args --report "${report}")
  endif()
  if(ARG_JUNIT)
    cmake_path(ABSOLUTE_PATH ARG_JUNIT BASE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}" OUTPUT_VARIABLE junit)
    list(APPEND args --junit "${junit}")
  endif()
  foreach(dir IN LISTS ARG_ALLOW_PATH)
    cmake_path(ABSOLUTE_PATH dir BASE_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}" OUTPUT_VARIABLE dir)
    list(APPEND args --allow-path "${dir}")
  endforeach()
  add_test(NAME "${name}" COMMAND "${rotviz}" ${args})
  set_tests_properties("${name}" PROPERTIES LABELS golden)
endfunction()
