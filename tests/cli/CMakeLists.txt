# SPDX-License-Identifier: MIT
# CLI tests run the built rotviz binary as a user would and check exit codes, messages and JSON.
find_package(nlohmann_json 3.11 REQUIRED)
find_package(PNG REQUIRED)  # diff_test.cpp writes and reads PNGs with libpng, independently of rotviz
add_executable(rotviz_cli_tests analyze_cli_test.cpp analyze_edges_test.cpp analyze_accuracy_test.cpp run_binary.cpp diff_test.cpp)
target_include_directories(rotviz_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_cli_tests PRIVATE rotviz_core rotviz_warnings GTest::gtest_main nlohmann_json::nlohmann_json PNG::PNG)
target_compile_definitions(rotviz_cli_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>")
add_dependencies(rotviz_cli_tests rotviz)
gtest_discover_tests(rotviz_cli_tests PROPERTIES LABELS cli)

# Scene files through `rotviz render` (needs OSMesa): labelled render.
add_executable(rotviz_scene_tests scene_cli_test.cpp run_binary.cpp)
target_include_directories(rotviz_scene_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_scene_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_scene_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_scene_tests rotviz)
gtest_discover_tests(rotviz_scene_tests PROPERTIES LABELS render)

# The GL context's APIs (issue 19): EGL and OSMesa pixels alike, the fallback without EGL.
add_executable(rotviz_gl_context_tests gl_context_cli_test.cpp run_binary.cpp)
target_include_directories(rotviz_gl_context_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_gl_context_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_gl_context_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_gl_context_tests rotviz)
gtest_discover_tests(rotviz_gl_context_tests PROPERTIES LABELS render)

# The layout report of `rotviz render --layout` (issue 11): labelled render.
add_executable(rotviz_layout_tests layout_report_test.cpp layout_matrix_test.cpp animation_labels_test.cpp run_binary.cpp)
target_include_directories(rotviz_layout_tests PRIVATE ${PROJECT_SOURCE_DIR})
# layout_matrix_test builds each still in-process too (rotviz_app_lib) for its arrowheads.
target_link_libraries(rotviz_layout_tests PRIVATE rotviz_app_lib rotviz_warnings GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rotviz_layout_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_layout_tests rotviz)
gtest_discover_tests(rotviz_layout_tests TEST_FILTER "-Colorblind/*" PROPERTIES LABELS render)
# The layout matrix in the colour-blind palette: the same code under other colours, so one test,
# added by name, in the release pass only (e2e: under ASan it would double the matrix's time).
add_test(NAME LayoutMatrix.Colorblind COMMAND rotviz_layout_tests --gtest_filter=Colorblind/*)
set_tests_properties(LayoutMatrix.Colorblind PROPERTIES LABELS "render;e2e" TIMEOUT 600)

# Golden images of assets/scenes/ (tests/golden/, regenerated only by scripts/update-goldens.sh).
add_executable(rotviz_golden_tests golden_test.cpp run_binary.cpp)
target_include_directories(rotviz_golden_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_golden_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_golden_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes" ROTVIZ_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  ROTVIZ_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(rotviz_golden_tests rotviz)
gtest_discover_tests(rotviz_golden_tests PROPERTIES LABELS golden)

# `rotviz animate` (needs OSMesa): frames, manifest, parts, resume, errors, SIGTERM, video.
add_executable(rotviz_animate_tests animate_test.cpp run_binary.cpp)
target_include_directories(rotviz_animate_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_animate_tests PRIVATE rotviz_core rotviz_render rotviz_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(rotviz_animate_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>")
add_dependencies(rotviz_animate_tests rotviz)
gtest_discover_tests(rotviz_animate_tests PROPERTIES LABELS render)

# `rotviz animate`'s peak memory flat in the frame count (whole processes: release pass only).
add_executable(rotviz_animate_memory_tests animate_memory_test.cpp run_binary.cpp)
target_include_directories(rotviz_animate_memory_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_animate_memory_tests PRIVATE rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_animate_memory_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>")
add_dependencies(rotviz_animate_memory_tests rotviz)
# One test, added by name: gtest_discover_tests would flatten the list "render;e2e" into two
# properties, and the test would lose its e2e label (and run under ASan, whose heap is not flat).
add_test(NAME AnimateMemory.PeakMemoryIsFlatInTheFrameCount COMMAND rotviz_animate_memory_tests)
set_tests_properties(AnimateMemory.PeakMemoryIsFlatInTheFrameCount PROPERTIES LABELS "render;e2e" TIMEOUT 300)

# Issue 5, hardening: the catalogue of bad inputs (one table, each row a test), the paths a scene
# may touch (--allow-path), and SIGKILL mid-animation then --resume. They run the built binary and
# need OSMesa for the rows that draw; labelled render.
add_executable(rotviz_hardening_tests bad_input_catalogue_test.cpp scene_paths_test.cpp kill_test.cpp run_binary.cpp)
target_include_directories(rotviz_hardening_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_hardening_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_compile_definitions(rotviz_hardening_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_FONT_SANS="${ROTVIZ_FONT_SANS}")  # the font the catalogue breaks in a mount namespace
add_dependencies(rotviz_hardening_tests rotviz)
gtest_discover_tests(rotviz_hardening_tests PROPERTIES LABELS render TIMEOUT 600)

# Animation goldens: keyframes + per-frame fingerprints of every animated scene (tests/golden/animations/).
add_executable(rotviz_animation_golden_tests animation_golden_test.cpp run_binary.cpp)
target_include_directories(rotviz_animation_golden_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_animation_golden_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main
  nlohmann_json::nlohmann_json)
target_compile_definitions(rotviz_animation_golden_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes" ROTVIZ_GOLDEN_DIR="${PROJECT_SOURCE_DIR}/tests/golden"
  ROTVIZ_BUILD_DIR="${PROJECT_BINARY_DIR}")
add_dependencies(rotviz_animation_golden_tests rotviz)
gtest_discover_tests(rotviz_animation_golden_tests PROPERTIES LABELS golden)

# Vector figures (rotviz/render/vector): PDF, SVG, EPS checked with poppler-utils, qpdf,
# librsvg2-bin and ghostscript (label vector); the pdflatex compile test has its own executable, label latex.
add_executable(rotviz_vector_cli_tests vector_cli_test.cpp vector_seam_test.cpp png_pdf_elements_test.cpp run_binary.cpp)
target_include_directories(rotviz_vector_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_vector_cli_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_vector_cli_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_vector_cli_tests rotviz)
gtest_discover_tests(rotviz_vector_cli_tests PROPERTIES LABELS vector)
add_executable(rotviz_vector_latex_tests vector_latex_test.cpp run_binary.cpp)
target_include_directories(rotviz_vector_latex_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_vector_latex_tests PRIVATE rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_vector_latex_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_vector_latex_tests rotviz)
gtest_discover_tests(rotviz_vector_latex_tests PROPERTIES LABELS latex)

# Issue 14: the CLI conventions (did you mean, help, --version/--quiet everywhere, -o -, a scene
# of -, -o DIR/) and `rotviz scene FIG.png | rotviz render -` remaking a figure; labelled render.
add_executable(rotviz_conventions_tests conventions_test.cpp remake_test.cpp run_binary.cpp)
target_include_directories(rotviz_conventions_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_conventions_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_conventions_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_conventions_tests rotviz)
gtest_discover_tests(rotviz_conventions_tests PROPERTIES LABELS render)

# Figures in words and quiet cases (issue 11): alt text in PNG/SVG/PDF and --alt-text,
# --nearest-rotation for render and animate, the far-point warning. Labelled render.
add_executable(rotviz_figure_words_tests figure_words_test.cpp run_binary.cpp)
target_include_directories(rotviz_figure_words_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(rotviz_figure_words_tests PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(rotviz_figure_words_tests PRIVATE ROTVIZ_BINARY="$<TARGET_FILE:rotviz>"
  ROTVIZ_SCENES_DIR="${PROJECT_SOURCE_DIR}/assets/scenes")
add_dependencies(rotviz_figure_words_tests rotviz)
gtest_discover_tests(rotviz_figure_words_tests PROPERTIES LABELS render)
