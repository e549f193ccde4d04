// SPDX-License-Identifier: MIT
/// Outlines cut on the CPU (rotviz/render/gl/outline_visibility.hpp, Renderer::set_place_outlines):
/// with translucent bodies the seen and hidden runs of every outline are found exactly from the
/// figure model and drawn as plain tubes. Against the per-sample hidden-line shader they differ
/// only in a few pixels — at the cuts, and where the shader hid the inner half of a silhouette
/// over an oblique face — in many poses, both bodies, both themes, perspective, supersampling
/// and a transparent background; and the cut itself is where the geometry says.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "rotviz/core/path.hpp"
#include "rotviz/render/gl/outline_visibility.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

gl::Renderer& renderer() { return testing::shared_renderer(); }

/// The built-in default's figure options (translucent body and ghost, edges on), 640×360.
figure::FigureOptions translucent_options() {
  figure::FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.overlay.enabled = false;
  return o;
}

image::Image render(const figure::FigureOptions& o, const Eigen::Matrix3d& pose, bool place) {
  renderer().set_place_outlines(place);
  image::Image img = renderer().render(testing::reference_analysis(), o, pose);
  renderer().set_place_outlines(true);
  return img;
}

std::size_t differing_pixels(const image::Image& a, const image::Image& b) {
  if (a.width != b.width || a.height != b.height) return a.pixel_count() + b.pixel_count();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    if (!std::equal(a.rgba.begin() + 4 * i, a.rgba.begin() + 4 * i + 4, b.rgba.begin() + 4 * i)) ++differ;
  return differ;
}

/// Differing pixels allowed against the shader: a cut ends a tube in a cap of its pen's radius
/// (~1 px) where the shader's per-sample test ended it along the hiding face's edge, and the
/// shader hid up to half of a silhouette's tube where an oblique face comes nearer than its
/// bias (the built-in default at 1280×720: 0.01–0.07 % of the pixels). Drawing every hidden
/// run with the seen pen instead fails every case here.
constexpr double kMaxShare = 0.003;

/// Renders `o` along the reference rotation's path with and without the CPU cut: every frame
/// near the shader's pixels, and hidden runs cut on the CPU in some frame (else the case tests
/// nothing) with nothing left to the shader.
void expect_near_shader(const figure::FigureOptions& o) {
  const core::GeodesicPath path(testing::reference_matrix());
  std::size_t hidden = 0;
  for (const double u : {0.0, 0.2, 0.45, 0.7, 1.0}) {
    const Eigen::Matrix3d pose = path.at(u);
    const figure::Figure fig = renderer().build(figure::figure_input(testing::reference_analysis(), pose), o);
    const gl::RasterMeshes m = gl::tessellate(fig);
    hidden += m.outline_hidden_flat.triangle_count();
    EXPECT_TRUE(m.outline.indices.empty() && m.outline_hidden.indices.empty() && m.body_depth.indices.empty())
        << "left to the shader at u = " << u;
    const image::Image shader = render(o, pose, false), cut = render(o, pose, true);
    EXPECT_LE(static_cast<double>(differing_pixels(shader, cut)), kMaxShare * static_cast<double>(cut.pixel_count()))
        << "at u = " << u;
  }
  EXPECT_GT(hidden, 0u) << "no hidden run was cut: the case does not test the cut";
}

TEST(OutlinePlacement, DefaultFigureAlongThePath) { expect_near_shader(translucent_options()); }

TEST(OutlinePlacement, ReferenceBoxDarkTheme) {
  figure::FigureOptions o = translucent_options();
  o.body.kind = figure::BodyKind::reference_box;
  o.style.theme = figure::Theme::dark;
  expect_near_shader(o);
}

TEST(OutlinePlacement, SupersampledOnATransparentBackground) {
  figure::FigureOptions o = translucent_options();
  o.output.supersample = 2;
  o.style.transparent_background = true;
  expect_near_shader(o);
}

TEST(OutlinePlacement, OtherViews) {
  figure::FigureOptions o = translucent_options();
  for (const auto& [azimuth, elevation] : {std::pair{-60.0, 35.0}, std::pair{135.0, -20.0}, std::pair{20.0, 80.0}}) {
    o.camera.azimuth_deg = azimuth;
    o.camera.elevation_deg = elevation;
    expect_near_shader(o);
  }
}

/// Under perspective window space is still affine per segment: the cut holds there too.
TEST(OutlinePlacement, Perspective) {
  figure::FigureOptions o = translucent_options();
  o.camera.projection = figure::Projection::perspective;
  expect_near_shader(o);
}

/// The PNG and the PDF hide the same parts of the outlines, by construction (both cut by
/// render/figure/hidden_lines with one tolerance): along the built-in default's path, the
/// outlines' hidden length in pixels is the same in the raster's parts and in the vector
/// backend's lines drawn with the hidden pen, and so is their seen length.
TEST(OutlinePlacement, HidesWhatTheVectorBackendHides) {
  const figure::FigureOptions o = translucent_options();
  const core::GeodesicPath path(testing::reference_matrix());
  for (const double u : {0.0, 0.3, 0.6, 1.0}) {
    const figure::Figure fig = renderer().build(figure::figure_input(testing::reference_analysis(), path.at(u)), o);
    const gl::OutlineVisibility v(fig);
    const figure::Camera& cam = fig.camera;
    double png_hidden = 0, png_seen = 0;
    glm::vec4 hidden_color{0};
    std::vector<float> seen_widths;  // px: the silhouette's and the creases' pens
    for (const figure::Primitive& p : fig.primitives) {
      const auto* l = std::get_if<figure::Polyline>(&p);
      if (!l || !l->hidden) continue;
      hidden_color = l->hidden->color;
      seen_widths.push_back(l->pen.width.px);
      std::vector<glm::vec3> pts = l->points;
      if (l->closed && pts.size() > 2) pts.push_back(pts.front());
      for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        for (const auto& part : v.split(pts[i], pts[i + 1], l->pen.width.world))
          (part.plane >= 0 ? png_hidden : png_seen) += glm::length(glm::vec2(cam.to_pixel(part.b) - cam.to_pixel(part.a)));
    }
    double pdf_hidden = 0, pdf_seen = 0;
    for (const vector::DrawItem& item : vector::hidden_surface_removal(vector::vector_scene(fig)).items)
      if (const auto* line = std::get_if<vector::Line>(&item); line && line->element == figure::Element::body) {
        if (line->color == hidden_color) pdf_hidden += glm::length(line->b - line->a);
        else if (std::find(seen_widths.begin(), seen_widths.end(), line->width_px) != seen_widths.end())
          pdf_seen += glm::length(line->b - line->a);
      }
    EXPECT_GT(png_hidden, 50.0) << "at u = " << u << ": no hidden outline, the case tests nothing";
    EXPECT_NEAR(png_hidden, pdf_hidden, 0.5) << "at u = " << u;
    EXPECT_NEAR(png_seen, pdf_seen, 0.5) << "at u = " << u;
  }
}

/// An opaque body's back edges are left out (the hidden-edge convention, docs/guide/render.md): its
/// outline has no hidden pen, so nothing is placed on the CPU nor marked in the stencil — the
/// edges are ordinary lines the depth test hides.
TEST(OutlinePlacement, OpaqueBodiesPlaceNothing) {
  figure::FigureOptions o = translucent_options();
  o.body.opacity = o.body.ghost_opacity = 1.0f;
  const figure::Figure fig = renderer().build(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o);
  const gl::RasterMeshes m = gl::tessellate(fig);
  EXPECT_TRUE(m.outline_front.indices.empty());
  EXPECT_TRUE(m.outline.indices.empty());
  EXPECT_TRUE(m.outline_hidden.indices.empty() && m.outline_hidden_flat.indices.empty());
  o.body.opacity = o.body.ghost_opacity = 0.5f;  // the same figure in glass has outlines to place
  const gl::RasterMeshes glass = gl::tessellate(renderer().build(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o));
  EXPECT_FALSE(glass.outline.indices.empty() && glass.outline_front.indices.empty());
}

/// The cut itself, on one translucent square facing the camera: a segment in front of it is
/// seen whole, one behind it hidden where the square covers it and cut exactly at the square's
/// edge, one lying on it seen; a hidden part's pen lies on the square, a hair in front of it,
/// over the same pixels.
TEST(OutlinePlacement, SegmentAgainstOneSquare) {
  figure::FigureOptions o = translucent_options();
  o.show = figure::FigureElements{};
  const figure::Figure base = renderer().build(figure::figure_input(testing::reference_analysis(), testing::reference_matrix()), o);
  figure::Figure fig;
  fig.camera = base.camera;
  const figure::Camera& cam = fig.camera;
  // A square of side 1 through the target, facing the eye.
  figure::Surface s;
  s.element = figure::Element::body;
  s.positions = {cam.target - 0.5f * cam.right - 0.5f * cam.up, cam.target + 0.5f * cam.right - 0.5f * cam.up,
                 cam.target + 0.5f * cam.right + 0.5f * cam.up, cam.target - 0.5f * cam.right + 0.5f * cam.up};
  s.normals.assign(4, cam.to_eye);
  s.colors.assign(4, glm::vec4(0.5f, 0.5f, 0.5f, 0.4f));
  s.indices = {0, 1, 2, 0, 2, 3};
  fig.primitives.push_back(s);
  figure::Polyline edge;
  edge.element = figure::Element::body;
  edge.points = {cam.target, cam.target + cam.right};
  edge.pen.width.world = 0.02f;
  edge.hidden = edge.pen;
  fig.primitives.push_back(edge);
  const gl::OutlineVisibility v(fig);
  ASSERT_TRUE(v.usable());
  const auto split = [&](glm::vec3 offset) { return v.split(cam.target + offset - 0.3f * cam.right, cam.target + offset + 0.8f * cam.right, 0.02f); };
  const auto in_front = split(0.5f * cam.to_eye);
  ASSERT_EQ(in_front.size(), 1u);
  EXPECT_EQ(in_front[0].plane, -1) << "in front of the square";
  // Behind it, from inside to beyond its right edge at target + 0.5 right: hidden, then seen.
  const auto behind = split(-0.5f * cam.to_eye);
  ASSERT_EQ(behind.size(), 2u);
  EXPECT_GE(behind[0].plane, 0);
  EXPECT_EQ(behind[1].plane, -1);
  const glm::vec3 cut = cam.to_pixel(behind[0].b), edge_px = cam.to_pixel(cam.target + 0.5f * cam.right);
  EXPECT_NEAR(cut.x, edge_px.x, 1e-2) << "the cut is at the square's edge on screen";
  EXPECT_EQ(behind[0].b, behind[1].a);
  const glm::vec3 p = cam.target - 0.5f * cam.to_eye + 0.1f * cam.right, on = v.onto(behind[0].plane, p);
  EXPECT_NEAR(cam.to_pixel(on).x, cam.to_pixel(p).x, 1e-2);
  EXPECT_NEAR(cam.to_pixel(on).y, cam.to_pixel(p).y, 1e-2);
  const float ahead = glm::dot(on - cam.target, cam.to_eye);  // in front of the square, by a hair
  EXPECT_GT(ahead, 0.0f);
  EXPECT_LT(ahead, cam.world_per_pixel);
  // Behind the square's plane but above it on screen: seen.
  const auto beside = split(-0.5f * cam.to_eye + 2.0f * cam.up);
  ASSERT_EQ(beside.size(), 1u);
  EXPECT_EQ(beside[0].plane, -1);
  // Lying on the square: in front of it within the tolerance.
  const auto on_it = split(glm::vec3(0.0f));
  for (const auto& part : on_it) EXPECT_EQ(part.plane, -1);
}

}  // namespace
}  // namespace rotviz::render
