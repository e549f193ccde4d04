# SPDX-License-Identifier: MIT
# The figure model on the CPU (rotviz/render/figure): linked against rotviz_figure alone, so a
# GL, image or ImGui dependency creeping into the model fails to link here. Label "figure".
add_executable(figure_model_test figure_model_test.cpp panel_content_test.cpp panel_rows_test.cpp alt_text_test.cpp
  line_conventions_test.cpp color_science_test.cpp label_text_test.cpp panel_layout_test.cpp)
target_link_libraries(figure_model_test PRIVATE rotviz_figure rotviz_warnings GTest::gtest_main)
gtest_discover_tests(figure_model_test PROPERTIES LABELS figure)

# The include rules between the rooms of rotviz/render, and app/ reaching no GL header.
add_test(NAME render.include_rules COMMAND bash ${PROJECT_SOURCE_DIR}/tests/render/include_rules.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(render.include_rules PROPERTIES LABELS figure)
