// SPDX-License-Identifier: MIT
/// The region resolve (rotviz/render/gl/covered_region.hpp, Renderer::set_region_resolve): the rectangle
/// and the cells the renderer resolves (covered_cells) hold every pixel the figure's triangles
/// touch, and a render that resolves only them gives the
/// very pixels of a render that resolves the whole framebuffer — with the overlay, a transparent
/// background, supersampling, perspective, a figure running off the picture, and in sequence.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "rotviz/render/gl/covered_region.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

gl::Renderer& renderer() { return testing::shared_renderer(); }
gl::Overlay& overlay() { return testing::shared_overlay(); }

figure::FigureInput reference_input() { return figure::figure_input(testing::reference_analysis(), testing::reference_matrix()); }

/// The rectangle the renderer resolves for `o` (as rotviz/render/gl/renderer.cpp computes it).
gl::WindowRect region_of(const figure::FigureOptions& o, int margin_px = 2) {
  const figure::Figure fig = renderer().build(reference_input(), o);
  const gl::RasterMeshes m = gl::tessellate(fig);
  const gl::TriangleMesh* meshes[] = {&m.opaque,         &m.opaque_two_sided, &m.outline,   &m.outline_front,
                                  &m.outline_hidden, &m.translucent,      &m.plane_disc};
  return gl::covered_region(meshes, fig.camera.view_projection(), fig.camera.width, fig.camera.height, margin_px);
}

image::Image render(const figure::FigureOptions& o, bool region, bool with_overlay) {
  renderer().set_region_resolve(region);
  const auto a = testing::reference_analysis();
  figure::PanelExtras x;
  x.t = 0.25;
  x.frame_index = 3;
  x.frame_count = 12;
  image::Image img = with_overlay ? renderer().render(a, o, testing::reference_matrix(), overlay().pass(a, o, x))
                           : renderer().render(a, o, testing::reference_matrix());
  renderer().set_region_resolve(true);
  return img;
}

/// Pixels that differ, and where the first one is.
::testing::AssertionResult same_pixels(const image::Image& a, const image::Image& b) {
  if (a.width != b.width || a.height != b.height)
    return ::testing::AssertionFailure() << "sizes differ: " << a.width << "x" << a.height << " vs " << b.width << "x"
                                         << b.height;
  std::size_t differ = 0, first = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    if (!std::equal(a.rgba.begin() + 4 * i, a.rgba.begin() + 4 * i + 4, b.rgba.begin() + 4 * i)) {
      if (differ++ == 0) first = i;
    }
  if (differ == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << differ << " pixels differ, the first at (" << first % a.width << ", "
                                       << first / a.width << ")";
}

/// Asserts that a render of `o` resolving only its region has the pixels of a full resolve.
void expect_same_pixels_as_full_resolve(const figure::FigureOptions& o, bool with_overlay) {
  const image::Image full = render(o, false, with_overlay);
  const image::Image part = render(o, true, with_overlay);
  EXPECT_TRUE(same_pixels(full, part));
}

/// The same, after asserting that `o` really resolves less than the whole framebuffer.
void expect_region_render_is_exact(const figure::FigureOptions& o, bool with_overlay) {
  const gl::WindowRect r = region_of(o);
  const int w = o.output.width * o.output.supersample, h = o.output.height * o.output.supersample;
  ASSERT_FALSE(r.empty());
  ASSERT_LT(static_cast<long>(r.width) * r.height, static_cast<long>(w) * h) << "the case resolves everything";
  expect_same_pixels_as_full_resolve(o, with_overlay);
}

TEST(RegionResolve, DefaultFigureWithPanelAndLabels) {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  expect_region_render_is_exact(o, true);
}

TEST(RegionResolve, OpaqueReferenceFigureWithoutOverlay) {
  expect_region_render_is_exact(testing::reference_options(), false);
}

TEST(RegionResolve, OpaqueUserMeshLargerThanTheRest) {
  // A user mesh is drawn two-sided (its winding is unknown): the region must hold it too. No
  // feature edges, so nothing else marks its outline.
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.body.kind = figure::BodyKind::mesh;
  o.body.mesh.positions = {2.5f, 0, 0, -1.25f, 2.2f, 0, -1.25f, -2.2f, 0, 0, 0, 2.5f};
  o.body.mesh.indices = {0, 1, 3, 1, 2, 3, 2, 0, 3, 0, 2, 1};
  o.body.opacity = 1.0f;
  o.body.edges = false;
  o.show.plane = false;
  const figure::Figure fig = renderer().build(reference_input(), o);
  const gl::RasterMeshes m = gl::tessellate(fig);
  const gl::TriangleMesh* without_body[] = {&m.opaque, &m.translucent, &m.plane_disc};
  const gl::WindowRect rest = gl::covered_region(without_body, fig.camera.view_projection(), fig.camera.width, fig.camera.height, 2);
  ASSERT_LT(static_cast<long>(rest.width) * rest.height, static_cast<long>(region_of(o).width) * region_of(o).height)
      << "the mesh must reach beyond the rest of the figure for this case to mean anything";
  expect_region_render_is_exact(o, false);
}

TEST(RegionResolve, TransparentBackground) {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.style.transparent_background = true;
  expect_region_render_is_exact(o, true);
}

TEST(RegionResolve, Supersampled) {
  figure::FigureOptions o;
  o.output.width = 320;
  o.output.height = 180;
  o.output.supersample = 2;
  expect_region_render_is_exact(o, true);
}

TEST(RegionResolve, DarkThemePanelBottomRight) {
  figure::FigureOptions o;
  o.output.width = 480;
  o.output.height = 270;
  o.style.theme = figure::Theme::dark;
  o.overlay.corner = figure::Corner::bottom_right;
  expect_region_render_is_exact(o, true);
}

TEST(RegionResolve, PerspectiveFarAway) {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.camera.projection = figure::Projection::perspective;
  o.camera.distance = 40.0;  // a small figure in the middle: a small region
  expect_region_render_is_exact(o, true);
}

TEST(RegionResolve, PerspectiveCloseUpRunsOffThePicture) {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.camera.projection = figure::Projection::perspective;
  o.camera.fov_deg = 60.0;
  o.camera.distance = 4.0;
  expect_same_pixels_as_full_resolve(o, true);
}

TEST(RegionResolve, SmallFigureAfterALargeOneIsTheSameAsAlone) {
  // What a larger figure left in the multisampled framebuffer must not show outside the next
  // figure's region.
  figure::FigureOptions small;
  small.output.width = 640;
  small.output.height = 360;
  small.camera.projection = figure::Projection::perspective;
  small.camera.distance = 60.0;
  const image::Image alone = render(small, false, false);
  figure::FigureOptions large = small;
  large.camera.distance = 5.0;
  large.camera.fov_deg = 70.0;
  render(large, true, false);
  EXPECT_TRUE(same_pixels(alone, render(small, true, false)));
}

// ---- covered_region itself -------------------------------------------------------------------

gl::TriangleMesh triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  gl::TriangleMesh m;
  const glm::vec3 n(0, 0, 1);
  const glm::vec4 col(1.0f);
  m.add_triangle(m.add_vertex(a, n, col), m.add_vertex(b, n, col), m.add_vertex(c, n, col));
  return m;
}

// Coordinates below are exact in binary, so the expected rectangles are exact too.

TEST(CoveredRegion, IsTheProjectedBoxRoundedOutwardsPlusTheMargin) {
  // Identity projection on a 100 × 50 framebuffer: NDC x −0.5 → 25 px, 0.25 → 62.5 px;
  // y −0.25 → 18.75 px, 0.625 → 40.625 px.
  const gl::TriangleMesh m = triangle({-0.5f, -0.25f, 0}, {0.25f, -0.25f, 0}, {0.0f, 0.625f, 0});
  const gl::TriangleMesh* meshes[] = {&m};
  EXPECT_EQ(gl::covered_region(meshes, glm::mat4(1.0f), 100, 50, 0), (gl::WindowRect{25, 18, 38, 23}));
  EXPECT_EQ(gl::covered_region(meshes, glm::mat4(1.0f), 100, 50, 2), (gl::WindowRect{23, 16, 42, 27}));
}

TEST(CoveredRegion, IsClippedToTheFramebufferAndEmptyOffIt) {
  const gl::TriangleMesh across = triangle({-3, -3, 0}, {3, -3, 0}, {0, 0.5f, 0});
  const gl::TriangleMesh* a[] = {&across};
  EXPECT_EQ(gl::covered_region(a, glm::mat4(1.0f), 100, 50, 2), (gl::WindowRect{0, 0, 100, 40}));
  const gl::TriangleMesh off = triangle({1.5f, 0, 0}, {2, 0, 0}, {2, 1, 0});
  const gl::TriangleMesh* o[] = {&off};
  EXPECT_TRUE(gl::covered_region(o, glm::mat4(1.0f), 100, 50, 2).empty());
}

TEST(CoveredRegion, NoTrianglesIsEmptyAndTheirVerticesDoNotCount) {
  gl::TriangleMesh loose;  // vertices, no triangle
  loose.add_vertex({0.9f, 0.9f, 0}, {0, 0, 1}, glm::vec4(1.0f));
  const gl::TriangleMesh* none[] = {&loose};
  EXPECT_TRUE(gl::covered_region(none, glm::mat4(1.0f), 100, 50, 2).empty());
  const gl::TriangleMesh m = triangle({-0.125f, -0.125f, 0}, {0.125f, -0.125f, 0}, {0, 0.125f, 0});
  const gl::TriangleMesh* both[] = {&loose, &m};
  EXPECT_EQ(gl::covered_region(both, glm::mat4(1.0f), 100, 50, 0), (gl::WindowRect{43, 21, 14, 8}));
}

TEST(CoveredRegion, AVertexBehindTheEyeGivesTheWholeFramebuffer) {
  // A perspective projection from the origin looking down −z (clip w = −z): z = +1 is behind
  // the eye.
  const glm::mat4 p(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, -1), glm::vec4(0, 0, -0.2f, 0));
  const gl::TriangleMesh front = triangle({-0.25f, -0.25f, -2}, {0.25f, -0.25f, -2}, {0, 0.25f, -2});
  const gl::TriangleMesh* f[] = {&front};
  EXPECT_EQ(gl::covered_region(f, p, 100, 50, 0), (gl::WindowRect{43, 21, 14, 8}));
  const gl::TriangleMesh behind = triangle({-0.25f, -0.25f, -2}, {0.25f, -0.25f, -2}, {0, 0.25f, 1});
  const gl::TriangleMesh* b[] = {&behind};
  EXPECT_EQ(gl::covered_region(b, p, 100, 50, 0), (gl::WindowRect{0, 0, 100, 50}));
}

TEST(CoveredRegion, HoldsEveryVertexOfTheDefaultFigure) {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.camera.projection = figure::Projection::perspective;
  const figure::Figure fig = renderer().build(reference_input(), o);
  const gl::WindowRect r = region_of(o, 0);
  ASSERT_FALSE(r.empty());
  const gl::RasterMeshes meshes = gl::tessellate(fig);
  for (const gl::TriangleMesh* m : {&meshes.opaque, &meshes.translucent, &meshes.plane_disc})
    for (const gl::Vertex& v : m->vertices) {
      const glm::vec3 px = fig.camera.to_pixel(v.position);  // y down
      const float gl_y = static_cast<float>(fig.camera.height) - px.y;
      EXPECT_GE(px.x, static_cast<float>(r.x));
      EXPECT_LE(px.x, static_cast<float>(r.x + r.width));
      EXPECT_GE(gl_y, static_cast<float>(r.y));
      EXPECT_LE(gl_y, static_cast<float>(r.y + r.height));
    }
}

// ---- covered_cells ---------------------------------------------------------------------------

std::vector<gl::WindowRect> cells_of(const gl::TriangleMesh& m, int width, int height, int margin_px) {
  const gl::TriangleMesh* meshes[] = {&m};
  return gl::covered_cells(meshes, glm::mat4(1.0f), width, height, margin_px, 16);
}

TEST(CoveredCells, ADiagonalTriangleTakesTheCellsAlongItNotItsBox) {
  // Identity projection on 64 × 64: NDC ∓0.9375 → 2 / 62 px, 0.8125 → 58 px. The triangle
  // (2, 2), (62, 62), (62, 58) spans rows of cells at x [2, 17], [16, 34.1], [32, 51.3], [48, 62].
  const gl::TriangleMesh m = triangle({-0.9375f, -0.9375f, 0}, {0.9375f, 0.9375f, 0}, {0.9375f, 0.8125f, 0});
  const std::vector<gl::WindowRect> expected{{0, 0, 32, 16}, {16, 16, 32, 16}, {32, 32, 32, 16}, {48, 48, 16, 16}};
  EXPECT_EQ(cells_of(m, 64, 64, 0), expected);  // 10 of the box's 16 cells
  // 2 px of margin: the bands y [14, 34], [30, 50], [46, 66] and x 2 px wider on both sides.
  EXPECT_EQ(cells_of(m, 64, 64, 2),
            (std::vector<gl::WindowRect>{{0, 0, 32, 16}, {0, 16, 48, 16}, {16, 32, 48, 16}, {32, 48, 32, 16}}));
}

TEST(CoveredCells, TheMarginReachesIntoTheNextCellAndCellsAreClippedToTheFramebuffer) {
  // On 100 × 50 (cells of 16: the last column 4 px wide, the last row 2 px high): a triangle
  // at x [12.5, 15], y [12.5, 15] lies in cell (0, 0); 2 px of margin reach the cells beside it.
  const gl::TriangleMesh m = triangle({-0.75f, -0.5f, 0}, {-0.7f, -0.5f, 0}, {-0.7f, -0.4f, 0});
  EXPECT_EQ(cells_of(m, 100, 50, 0), (std::vector<gl::WindowRect>{{0, 0, 16, 16}}));
  EXPECT_EQ(cells_of(m, 100, 50, 2), (std::vector<gl::WindowRect>{{0, 0, 32, 16}, {0, 16, 32, 16}}));
  const gl::TriangleMesh corner = triangle({0.95f, 0.95f, 0}, {0.99f, 0.95f, 0}, {0.99f, 0.99f, 0});
  EXPECT_EQ(cells_of(corner, 100, 50, 0), (std::vector<gl::WindowRect>{{96, 48, 4, 2}}));
}

TEST(CoveredCells, EmptyWithoutTrianglesOrOffTheFramebufferAndWholeBehindTheEye) {
  gl::TriangleMesh loose;
  loose.add_vertex({0.9f, 0.9f, 0}, {0, 0, 1}, glm::vec4(1.0f));
  EXPECT_TRUE(cells_of(loose, 100, 50, 2).empty());
  EXPECT_TRUE(cells_of(triangle({1.5f, 0, 0}, {2, 0, 0}, {2, 1, 0}), 100, 50, 2).empty());
  const glm::mat4 p(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, -1), glm::vec4(0, 0, -0.2f, 0));
  const gl::TriangleMesh behind = triangle({-0.25f, -0.25f, -2}, {0.25f, -0.25f, -2}, {0, 0.25f, 1});
  const gl::TriangleMesh* b[] = {&behind};
  EXPECT_EQ(gl::covered_cells(b, p, 100, 50, 0, 16), (std::vector<gl::WindowRect>{{0, 0, 100, 50}}));
}

TEST(CoveredCells, HoldEveryPixelTheFigureDrawsAndLessThanItsBox) {
  // A full resolve without the overlay: every pixel that is not the background lies in a cell.
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  const image::Image full = render(o, false, false);
  const figure::Figure fig = renderer().build(reference_input(), o);
  const gl::RasterMeshes m = gl::tessellate(fig);
  const gl::TriangleMesh* meshes[] = {&m.opaque,         &m.opaque_two_sided, &m.outline,   &m.outline_front,
                                  &m.outline_hidden, &m.outline_hidden_flat, &m.translucent, &m.plane_disc};
  const std::vector<gl::WindowRect> cells =
      gl::covered_cells(meshes, fig.camera.view_projection(), fig.camera.width, fig.camera.height, 2, 16);
  std::vector<bool> in(full.pixel_count(), false);
  long area = 0;
  for (const gl::WindowRect& r : cells) {
    area += static_cast<long>(r.width) * r.height;
    for (int y = r.y; y < r.y + r.height; ++y)
      for (int x = r.x; x < r.x + r.width; ++x) in[static_cast<std::size_t>(full.height - 1 - y) * full.width + x] = true;
  }
  const std::uint8_t* bg = full.rgba.data();  // the top-left corner: background
  std::size_t drawn = 0, outside = 0;
  for (std::size_t i = 0; i < full.pixel_count(); ++i) {
    if (std::equal(bg, bg + 4, full.rgba.data() + 4 * i)) continue;
    ++drawn;
    if (!in[i]) ++outside;
  }
  EXPECT_GT(drawn, 1000u);
  EXPECT_EQ(outside, 0u);
  const gl::WindowRect box = region_of(o);
  EXPECT_LT(area, static_cast<long>(box.width) * box.height * 9 / 10);  // the cells leave out some of the box
}

}  // namespace
}  // namespace rotviz::render
