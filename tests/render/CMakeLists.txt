# SPDX-License-Identifier: MIT
# Render tests: need OSMesa (llvmpipe), labelled "render" (ctest -L render).

# rotviz_render_test(NAME SOURCES…): a GoogleTest executable against rotviz_render.
function(rotviz_render_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rotviz_render rotviz_warnings GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS render)
  # The same tests under the GL context auto does not choose (auto prefers EGL): ctest -L gl_osmesa.
  gtest_discover_tests(${name} TEST_PREFIX osmesa. PROPERTIES LABELS gl_osmesa ENVIRONMENT ROTVIZ_GL=osmesa)
endfunction()

rotviz_render_test(gl_context_test gl_context_test.cpp)
rotviz_render_test(draw_test draw_test.cpp)  # the public figure call, rotviz/render/draw.hpp

# The figure model on the CPU alone (rotviz/render/figure): tests/render/figure/.
add_subdirectory(figure)

# Image I/O and comparison: no GL, labelled "render" too (ctest -L render runs them with the rest).
find_package(PNG REQUIRED)   # the tests check files with libpng and zlib directly
find_package(ZLIB REQUIRED)
add_executable(render_image_test png_test.cpp downsample_test.cpp compare_test.cpp atomic_file_test.cpp outline_test.cpp)
target_link_libraries(render_image_test PRIVATE rotviz_render rotviz_warnings PNG::PNG ZLIB::ZLIB GTest::gtest_main)
gtest_discover_tests(render_image_test PROPERTIES LABELS render)

# figure_tool OUT_DIR: renders the reference and gallery figures to PNGs and prints stage times.
add_executable(figure_tool figure_tool.cpp)
target_link_libraries(figure_tool PRIVATE rotviz_render rotviz_warnings)

add_executable(figure_dump figure_dump.cpp)
target_link_libraries(figure_dump PRIVATE rotviz_render rotviz_warnings)
rotviz_render_test(figure_render_test figure_render_test.cpp)
target_compile_definitions(figure_render_test PRIVATE ROTVIZ_FIGURE_DUMP="$<TARGET_FILE:figure_dump>")
add_dependencies(figure_render_test figure_dump)

# The baked-in overlay: ImGui panel, label placement, fonts (rotviz/render/gl/overlay.hpp, labels.hpp, font.hpp).
rotviz_render_test(overlay_test overlay_test.cpp overlay_labels_test.cpp)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)  # the atlas test builds an OverlayFonts in its own ImGui context
target_link_libraries(overlay_test PRIVATE PkgConfig::IMGUI)
rotviz_render_test(label_layout_test label_layout_test.cpp)  # PNG and vector receive one label layout

rotviz_render_test(gl_camera_test gl_camera_test.cpp)

# Depth peeling against a CPU ray cast of crossing translucent boxes, and against the vector
# backend's BSP order; hidden-line pens (tests/render/gl/).
rotviz_render_test(gl_translucency_test gl/translucency_test.cpp)
target_link_libraries(gl_translucency_test PRIVATE rotviz_vector)  # the vector backend's layering, compared

# Panel-aware auto-fit: the figure beside the overlay panel, never under it.
rotviz_render_test(figure_panel_test figure_panel_test.cpp)
# The panel laid out once: the PNG and the vector backend receive the same layout.
rotviz_render_test(panel_parity_test panel_parity_test.cpp)

# Closed, outward-wound opaque geometry (what back-face culling needs) and D's triangulation.
rotviz_render_test(closed_surface_test closed_surface_test.cpp)

# Back-face culling of the figure's closed opaque mesh changes at most a sample of a few pixels.
rotviz_render_test(cull_pixels_test cull_pixels_test.cpp)

# The region resolve: resolving only the figure's rectangle gives the pixels of a full resolve.
rotviz_render_test(region_resolve_test region_resolve_test.cpp)

# Outlines cut on the CPU (gl/outline_visibility.hpp): near the hidden-line shader's pixels, cut where the geometry says.
rotviz_render_test(outline_placement_test outline_placement_test.cpp)
target_link_libraries(outline_placement_test PRIVATE rotviz_vector)  # the vector backend's hidden lines, compared

# The shader MSAA resolve gives glBlitFramebuffer's pixels.
rotviz_render_test(msaa_resolve_test msaa_resolve_test.cpp)

# The vector backend on the CPU (rotviz/render/vector): hand-made hidden-surface cases, seams.
add_executable(vector_backend_test vector/hidden_surface_test.cpp vector/pdf_info_test.cpp vector/fill_outline_test.cpp vector/curve_fit_test.cpp)
target_link_libraries(vector_backend_test PRIVATE rotviz_vector rotviz_warnings GTest::gtest_main)
gtest_discover_tests(vector_backend_test PROPERTIES LABELS vector)
