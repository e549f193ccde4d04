# Render tests: need OSMesa (llvmpipe), labelled "render" (ctest -L render).

add_executable(gl_context_test gl_context_test.cpp)
target_link_libraries(gl_context_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(gl_context_test PROPERTIES LABELS render)

# Image I/O and comparison: no GL, labelled "render" too (ctest -L render runs them with the rest).
find_package(PNG REQUIRED)   # the tests check files with libpng and zlib directly
find_package(ZLIB REQUIRED)
add_executable(render_image_test png_test.cpp downsample_test.cpp compare_test.cpp atomic_file_test.cpp)
target_link_libraries(render_image_test PRIVATE rotviz_render rotviz_warnings PNG::PNG ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(render_image_test PROPERTIES LABELS render)

# figure_tool OUT_DIR: renders the reference and gallery figures to PNGs and prints stage times.
add_executable(figure_tool figure_tool.cpp)
target_link_libraries(figure_tool PRIVATE rotviz_render rotviz_warnings)

add_executable(figure_dump figure_dump.cpp)
target_link_libraries(figure_dump PRIVATE rotviz_render rotviz_warnings)
add_executable(figure_render_test figure_render_test.cpp)
target_link_libraries(figure_render_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
target_compile_definitions(figure_render_test PRIVATE ROTVIZ_FIGURE_DUMP="$<TARGET_FILE:figure_dump>")
add_dependencies(figure_render_test figure_dump)
gtest_discover_tests(figure_render_test PROPERTIES LABELS render)

# The baked-in overlay: ImGui panel, label placement, fonts (render/overlay.hpp, labels.hpp, font.hpp).
add_executable(overlay_test overlay_test.cpp overlay_labels_test.cpp)
target_link_libraries(overlay_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(overlay_test PROPERTIES LABELS render)

add_executable(gl_camera_test gl_camera_test.cpp)
target_link_libraries(gl_camera_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(gl_camera_test PROPERTIES LABELS render)

# Panel-aware auto-fit: the figure beside the overlay panel, never under it.
add_executable(figure_panel_test figure_panel_test.cpp)
target_link_libraries(figure_panel_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(figure_panel_test PROPERTIES LABELS render)

# Closed, outward-wound opaque geometry (what back-face culling needs) and D's triangulation.
add_executable(closed_surface_test closed_surface_test.cpp)
target_link_libraries(closed_surface_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(closed_surface_test PROPERTIES LABELS render)

# Back-face culling of the figure's closed opaque mesh changes at most a sample of a few pixels.
add_executable(cull_pixels_test cull_pixels_test.cpp)
target_link_libraries(cull_pixels_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(cull_pixels_test PROPERTIES LABELS render)

# The region resolve: resolving only the figure's rectangle gives the pixels of a full resolve.
add_executable(region_resolve_test region_resolve_test.cpp)
target_link_libraries(region_resolve_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(region_resolve_test PROPERTIES LABELS render)

# The shader MSAA resolve gives glBlitFramebuffer's pixels.
add_executable(msaa_resolve_test msaa_resolve_test.cpp)
target_link_libraries(msaa_resolve_test PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
gtest_discover_tests(msaa_resolve_test PROPERTIES LABELS render)
