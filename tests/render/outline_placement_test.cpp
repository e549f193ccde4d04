// SPDX-License-Identifier: MIT
/// Outlines placed on the CPU (rotviz/render/gl/outline_visibility.hpp, Renderer::set_place_outlines):
/// the pieces no body surface can hide, drawn without the hidden-line shader, give the very
/// pixels of a render that sends every piece through the shader — with a translucent body and
/// ghost in many poses, both bodies, both themes, perspective, supersampling and a transparent
/// background — and the placement's geometric test says "in front" only where it is.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <variant>

#include "rotviz/core/path.hpp"
#include "rotviz/render/gl/outline_visibility.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

Renderer& renderer() { return testing::shared_renderer(); }

/// The built-in default's figure options (translucent body and ghost, edges on), 640×360.
FigureOptions translucent_options() {
  FigureOptions o;
  o.output.width = 640;
  o.output.height = 360;
  o.overlay.enabled = false;
  return o;
}

Image render(const FigureOptions& o, const Eigen::Matrix3d& pose, bool place) {
  renderer().set_place_outlines(place);
  Image img = renderer().render(testing::reference_analysis(), o, pose);
  renderer().set_place_outlines(true);
  return img;
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) return a.pixel_count() + b.pixel_count();
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    if (!std::equal(a.rgba.begin() + 4 * i, a.rgba.begin() + 4 * i + 4, b.rgba.begin() + 4 * i)) ++differ;
  return differ;
}

/// Renders `o` along the reference rotation's path with and without placement: the same pixels
/// every time, and at least one frame with pieces placed (else the case tests nothing).
void expect_placement_exact(const FigureOptions& o) {
  const core::GeodesicPath path(testing::reference_matrix());
  std::size_t placed = 0;
  for (const double u : {0.0, 0.2, 0.45, 0.7, 1.0}) {
    const Eigen::Matrix3d pose = path.at(u);
    const Figure fig = renderer().build(figure_input(testing::reference_analysis(), pose), o);
    placed += tessellate(fig).outline_front.triangle_count();
    EXPECT_EQ(differing_pixels(render(o, pose, false), render(o, pose, true)), 0u) << "at u = " << u;
  }
  EXPECT_GT(placed, 0u) << "no outline piece was placed: the case does not test placement";
}

TEST(OutlinePlacement, DefaultFigureAlongThePath) { expect_placement_exact(translucent_options()); }

TEST(OutlinePlacement, ReferenceBoxDarkTheme) {
  FigureOptions o = translucent_options();
  o.body.kind = BodyKind::reference_box;
  o.style.theme = Theme::dark;
  expect_placement_exact(o);
}

TEST(OutlinePlacement, SupersampledOnATransparentBackground) {
  FigureOptions o = translucent_options();
  o.output.supersample = 2;
  o.style.transparent_background = true;
  expect_placement_exact(o);
}

TEST(OutlinePlacement, OtherViews) {
  FigureOptions o = translucent_options();
  for (const auto& [azimuth, elevation] : {std::pair{-60.0, 35.0}, std::pair{135.0, -20.0}, std::pair{20.0, 80.0}}) {
    o.camera.azimuth_deg = azimuth;
    o.camera.elevation_deg = elevation;
    expect_placement_exact(o);
  }
}

/// Under perspective the placement keeps its looser bound: still exact where it places.
TEST(OutlinePlacement, PerspectiveIsExact) {
  FigureOptions o = translucent_options();
  o.camera.projection = Projection::perspective;
  const core::GeodesicPath path(testing::reference_matrix());
  for (const double u : {0.0, 0.5, 1.0})
    EXPECT_EQ(differing_pixels(render(o, path.at(u), false), render(o, path.at(u), true)), 0u) << "at u = " << u;
}

/// An opaque body's back edges are left out (the hidden-edge convention, docs/guide/render.md): its
/// outline has no hidden pen, so nothing is placed on the CPU nor marked in the stencil — the
/// edges are ordinary lines the depth test hides.
TEST(OutlinePlacement, OpaqueBodiesPlaceNothing) {
  FigureOptions o = translucent_options();
  o.body.opacity = o.body.ghost_opacity = 1.0f;
  const Figure fig = renderer().build(figure_input(testing::reference_analysis(), testing::reference_matrix()), o);
  const RasterMeshes m = tessellate(fig);
  EXPECT_TRUE(m.outline_front.indices.empty());
  EXPECT_TRUE(m.outline.indices.empty());
  EXPECT_TRUE(m.outline_hidden.indices.empty());
  o.body.opacity = o.body.ghost_opacity = 0.5f;  // the same figure in glass has outlines to place
  const RasterMeshes glass = tessellate(renderer().build(figure_input(testing::reference_analysis(), testing::reference_matrix()), o));
  EXPECT_FALSE(glass.outline.indices.empty() && glass.outline_front.indices.empty());
}

/// The geometric test itself, on one translucent square facing the camera: a segment in front
/// of it is in front, one behind it is not, one beside it (off the square on screen) is.
TEST(OutlinePlacement, SegmentAgainstOneSquare) {
  FigureOptions o = translucent_options();
  o.show = FigureElements{};
  const Figure base = renderer().build(figure_input(testing::reference_analysis(), testing::reference_matrix()), o);
  Figure fig;
  fig.camera = base.camera;
  const Camera& cam = fig.camera;
  // A square of side 1 through the target, facing the eye.
  Surface s;
  s.element = Element::body;
  s.positions = {cam.target - 0.5f * cam.right - 0.5f * cam.up, cam.target + 0.5f * cam.right - 0.5f * cam.up,
                 cam.target + 0.5f * cam.right + 0.5f * cam.up, cam.target - 0.5f * cam.right + 0.5f * cam.up};
  s.normals.assign(4, cam.to_eye);
  s.colors.assign(4, glm::vec4(0.5f, 0.5f, 0.5f, 0.4f));
  s.indices = {0, 1, 2, 0, 2, 3};
  fig.primitives.push_back(s);
  Polyline edge;
  edge.element = Element::body;
  edge.points = {cam.target, cam.target + cam.right};
  edge.pen.width.world = 0.02f;
  edge.hidden = edge.pen;
  fig.primitives.push_back(edge);
  const OutlineVisibility v(fig);
  const float r = 0.01f;
  const auto seg = [&](glm::vec3 offset, glm::vec3 along) {
    const glm::vec3 p[] = {cam.target + offset - 0.3f * along, cam.target + offset + 0.3f * along};
    return v.in_front(p, false, r, 6, OutlineVisibility::Samples::all);
  };
  EXPECT_TRUE(seg(0.5f * cam.to_eye, cam.right)) << "in front of the square";
  EXPECT_FALSE(seg(-0.5f * cam.to_eye, cam.right)) << "behind the square";
  EXPECT_TRUE(seg(-0.5f * cam.to_eye + 2.0f * cam.up, cam.right)) << "behind the square's plane, beside it on screen";
  EXPECT_FALSE(seg(-0.5f * cam.to_eye + 0.5f * cam.up, cam.right)) << "behind its top edge, within the tube's radius";
  // Lying on the square: in front by at most the tube's radius, within the bias.
  EXPECT_TRUE(seg(glm::vec3(0.0f), cam.right));
  EXPECT_TRUE(v.in_front(std::vector<glm::vec3>{cam.target, cam.target + 0.2f * cam.up}, false, r, 6,
                         OutlineVisibility::Samples::front_most));
}

}  // namespace
}  // namespace rotviz::render
