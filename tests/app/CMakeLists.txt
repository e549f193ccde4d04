# SPDX-License-Identifier: MIT
# The fuzz targets' harnesses (fuzz/) without libFuzzer, replayed over their seed corpora
# (fuzz/corpus/<target>/) in every build: each seed — and each input a fuzzer once found a bug
# with, kept there — must still end in a clean result. Under the asan preset this runs them with
# ASan + UBSan; the fuzz preset (scripts/fuzz.sh) searches for new inputs.
find_package(CLI11 REQUIRED)
foreach(target fuzz_rotation_flags fuzz_scene fuzz_obj_mesh fuzz_png)
  add_executable(${target}_replay ${PROJECT_SOURCE_DIR}/fuzz/${target}.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
  target_link_libraries(${target}_replay PRIVATE rotviz_app_lib rotviz_render rotviz_warnings CLI11::CLI11)
  add_test(NAME FuzzCorpus.${target} COMMAND ${target}_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/${target})
  set_tests_properties(FuzzCorpus.${target} PROPERTIES LABELS cli)
endforeach()

# fuzz_font replays its synthetic seeds (fuzz/corpus/fuzz_font) and the truncated and
# offset-corrupted copies of the installed fonts fuzz/make_font_seeds.py writes (never committed).
pkg_check_modules(REPLAY_IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(REPLAY_FREETYPE REQUIRED IMPORTED_TARGET freetype2)
add_executable(fuzz_font_replay ${PROJECT_SOURCE_DIR}/fuzz/fuzz_font.cpp ${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_include_directories(fuzz_font_replay PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_font_replay PRIVATE rotviz_render rotviz_warnings PkgConfig::REPLAY_IMGUI PkgConfig::REPLAY_FREETYPE)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME FuzzCorpus.fuzz_font_seeds
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/fuzz/make_font_seeds.py ${CMAKE_CURRENT_BINARY_DIR}/fuzz_font_seeds)
set_tests_properties(FuzzCorpus.fuzz_font_seeds PROPERTIES LABELS cli FIXTURES_SETUP font_seeds)
add_test(NAME FuzzCorpus.fuzz_font
         COMMAND fuzz_font_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/fuzz_font ${CMAKE_CURRENT_BINARY_DIR}/fuzz_font_seeds)
# TIMEOUT: the seeds include the thin-line fonts (make_font_seeds.py hhea_line_37_units,
# hhea_zero_os2_line_1_unit) whose glyphs ImGui made thousands of pixels large — a crash or a
# unit of more than 20 s before each glyph was measured at its atlas size (font::glyph_bitmap_fits).
set_tests_properties(FuzzCorpus.fuzz_font PROPERTIES LABELS cli FIXTURES_REQUIRED font_seeds TIMEOUT 240)

# The animation's time line and the shares of --shard (rotviz/app/scene/animation.hpp); the recorded flags
# and the typo suggestions of the CLI, the scene a PNG, SVG or PDF recorded (rotviz/app/flags/recorded.hpp,
# suggest.hpp, recorded_scene.hpp).
add_executable(rotviz_app_tests animation_plan_test.cpp recorded_flags_test.cpp recorded_scene_test.cpp
  mesh_race_test.cpp explore_state_test.cpp write_figure_test.cpp
  euler_steps_test.cpp text_test.cpp name_table_test.cpp child_process_test.cpp folder_swap_test.cpp caption_test.cpp
  render_queue_test.cpp scene_palette_test.cpp scene_stills_test.cpp)
target_include_directories(rotviz_app_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(rotviz_app_tests PRIVATE ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
target_link_libraries(rotviz_app_tests PRIVATE rotviz_app_lib rotviz_warnings GTest::gtest_main)
gtest_discover_tests(rotviz_app_tests PROPERTIES LABELS core)

# Each input a fuzzer found a bug with, and the clean error it must give (also in the corpora).
add_executable(rotviz_fuzz_regression_tests fuzz_regression_test.cpp)
target_link_libraries(rotviz_fuzz_regression_tests PRIVATE rotviz_app_lib rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_fuzz_regression_tests PRIVATE ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
gtest_discover_tests(rotviz_fuzz_regression_tests PROPERTIES LABELS cli)

# The installed scene-file API (rotviz::scene) through its public header only.
add_executable(rotviz_scene_api_tests scene_api_test.cpp)
target_compile_definitions(rotviz_scene_api_tests PRIVATE ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
target_link_libraries(rotviz_scene_api_tests PRIVATE rotviz_scene rotviz_warnings GTest::gtest_main)
gtest_discover_tests(rotviz_scene_api_tests PROPERTIES LABELS core)
