// SPDX-License-Identifier: MIT
/// Panel-aware auto-fit (rotviz/render/figure/figure.hpp overlay_panel_reserve, rotviz/render/figure/camera.hpp): the figure
/// is framed beside the overlay panel, never under it, and the reserve holds the real panel.

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/gl/tessellate.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

gl::Renderer& renderer() { return testing::shared_renderer(); }
gl::Overlay& overlay() { return testing::shared_overlay(); }

struct Case {
  const char* name;
  figure::FigureOptions options;
};

std::vector<Case> cases() {
  std::vector<Case> out;
  const figure::Corner corners[] = {figure::Corner::top_left, figure::Corner::top_right, figure::Corner::bottom_left, figure::Corner::bottom_right};
  const char* names[] = {"top_left", "top_right", "bottom_left", "bottom_right"};
  for (int c = 0; c < 4; ++c) {
    figure::FigureOptions d;
    d.overlay.corner = corners[c];
    out.push_back({names[c], d});
    figure::FigureOptions r = testing::reference_options();
    r.overlay.enabled = true;
    r.overlay.corner = corners[c];
    out.push_back({names[c], r});
    figure::FigureOptions p = d;
    p.camera.projection = figure::Projection::perspective;
    p.camera.azimuth_deg = -50;
    p.camera.elevation_deg = 25;
    out.push_back({names[c], p});
  }
  figure::FigureOptions big;
  big.output.width = 1920;
  big.output.height = 1080;
  big.overlay.scale = 1.4f;
  out.push_back({"1920x1080 scale 1.4", big});
  figure::FigureOptions square;
  square.output.width = 720;
  square.output.height = 720;
  out.push_back({"720x720", square});
  figure::FigureOptions portrait;
  portrait.output.width = 600;
  portrait.output.height = 900;
  out.push_back({"600x900", portrait});
  figure::FigureOptions ss;
  ss.output.supersample = 2;
  out.push_back({"supersample 2", ss});
  figure::FigureOptions tall;  // the panel above the figure, shrunk to the width (it was cut off at the right)
  tall.output.width = 400;
  tall.output.height = 1200;
  out.push_back({"400x1200", tall});
  figure::FigureOptions wide;  // the panel beside the figure at 11 px text
  wide.output.width = 2000;
  wide.output.height = 300;
  out.push_back({"2000x300", wide});
  return out;
}

/// Every vertex of every drawn mesh, in framebuffer pixels.
std::vector<glm::vec3> projected(const figure::Figure& fig) {
  std::vector<glm::vec3> px;
  const gl::RasterMeshes meshes = gl::tessellate(fig);
  for (const gl::TriangleMesh* m : {&meshes.opaque, &meshes.opaque_two_sided, &meshes.translucent, &meshes.plane_disc})
    for (const gl::Vertex& v : m->vertices) px.push_back(fig.camera.to_pixel(v.position));
  return px;
}

TEST(PanelAwareFraming, NothingOfTheFigureLiesUnderThePanelAndAllOfItInThePicture) {
  const core::RotationAnalysis a = testing::reference_analysis();
  for (const Case& c : cases()) {
    const figure::Figure fig = renderer().build(figure::figure_input(a, testing::reference_matrix()), c.options);
    ASSERT_TRUE(fig.panel_reserve.has_value()) << c.name;
    const figure::PixelRect r = *fig.panel_reserve;
    const float W = static_cast<float>(fig.camera.width), H = static_cast<float>(fig.camera.height);
    int under = 0, outside = 0;
    for (const glm::vec3& p : projected(fig)) {
      under += r.contains(glm::vec2(p));
      outside += p.x < 0 || p.y < 0 || p.x > W || p.y > H;
    }
    EXPECT_EQ(under, 0) << c.name << ": vertices under the panel reserve";
    EXPECT_EQ(outside, 0) << c.name << ": vertices outside the picture";
    // The figure uses its band: it is not shrunk to nothing to avoid the panel.
    float min_x = W, max_x = 0, min_y = H, max_y = 0;
    for (const glm::vec3& p : projected(fig))
      min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x), min_y = std::min(min_y, p.y),
      max_y = std::max(max_y, p.y);
    const figure::PixelRect& f = fig.camera.frame;
    EXPECT_GT(std::max((max_x - min_x) / f.width(), (max_y - min_y) / f.height()), 0.75f) << c.name;
  }
}

TEST(PanelAwareFraming, ThePanelFitsTheImageAtLegibleSizesOrIsLeftOut) {
  const core::RotationAnalysis a = testing::reference_analysis();
  for (const auto& [w, h] : {std::pair(1280, 720), std::pair(400, 1200), std::pair(2000, 300), std::pair(1024, 1024)}) {
    figure::FigureOptions o;
    o.output.width = w;
    o.output.height = h;
    const figure::Figure fig = renderer().build(figure::figure_input(a, testing::reference_matrix()), o);
    ASSERT_TRUE(fig.panel_reserve.has_value()) << w << "x" << h;
    EXPECT_FALSE(fig.panel_left_out);
    const figure::PixelRect r = *fig.panel_reserve;
    EXPECT_LE(r.max.x, static_cast<float>(w)) << w << "x" << h;
    EXPECT_LE(r.max.y, static_cast<float>(h)) << w << "x" << h;
    // 15 px panel text at scale 1: never under 11 px.
    EXPECT_GE(15.0f * fig.overlay_scale, figure::kMinTextPx - 1e-3f) << w << "x" << h;
    EXPECT_GE(fig.label_font_px, figure::kMinTextPx) << w << "x" << h;
    // The figure keeps at least half the width (panel beside it) or half the height (above).
    EXPECT_TRUE(r.width() <= 0.5f * static_cast<float>(w) + 1.0f || r.height() <= 0.5f * static_cast<float>(h) + 1.0f);
    renderer().render(a, o, testing::reference_matrix(), overlay().pass(a, o));
    ASSERT_TRUE(overlay().last_report().panel.has_value());
    const figure::Rect drawn = *overlay().last_report().panel;
    EXPECT_LE(drawn.max.x, static_cast<float>(w)) << w << "x" << h << ": the panel is cut off";
    EXPECT_LE(drawn.max.y, static_cast<float>(h)) << w << "x" << h << ": the panel is cut off";
  }
  figure::FigureOptions small;  // 320×180: the compact form, never left out (issue 22)
  small.output.width = 320;
  small.output.height = 180;
  const figure::Figure compact = renderer().build(figure::figure_input(a, testing::reference_matrix()), small);
  ASSERT_TRUE(compact.panel_style.has_value());
  EXPECT_TRUE(compact.panel_style->compact);
  EXPECT_FALSE(compact.panel_left_out);
  renderer().render(a, small, testing::reference_matrix(), overlay().pass(a, small));
  ASSERT_TRUE(overlay().last_report().panel.has_value());
  EXPECT_LE(overlay().last_report().panel->width() * overlay().last_report().panel->height(), 0.12f * 320 * 180);
  figure::FigureOptions tiny;  // not even one row of 11 px text fits beside a figure: no panel, said so
  tiny.output.width = 120;
  tiny.output.height = 68;
  const figure::Figure fig = renderer().build(figure::figure_input(a, testing::reference_matrix()), tiny);
  EXPECT_FALSE(fig.panel_reserve.has_value());
  EXPECT_TRUE(fig.panel_left_out);
  renderer().render(a, tiny, testing::reference_matrix(), overlay().pass(a, tiny));
  EXPECT_FALSE(overlay().last_report().panel.has_value());
}

TEST(PanelAwareFraming, WithoutThePanelTheWholePictureIsUsed) {
  const core::RotationAnalysis a = testing::reference_analysis();
  figure::FigureOptions o;
  o.overlay.enabled = false;
  const figure::Figure fig = renderer().build(figure::figure_input(a, testing::reference_matrix()), o);
  EXPECT_FALSE(fig.panel_reserve.has_value());
  EXPECT_EQ(fig.camera.frame.min, glm::vec2(0.0f));
  EXPECT_EQ(fig.camera.frame.max, glm::vec2(1280.0f, 720.0f));
}

TEST(PanelAwareFraming, AllFramesOfAnAnimationShareOneCamera) {
  const core::RotationAnalysis a = testing::reference_analysis();
  const figure::FigureOptions o;
  const figure::Figure f0 = renderer().build(figure::figure_input(a, Eigen::Matrix3d::Identity()), o);
  const figure::Figure f1 = renderer().build(
      figure::figure_input(a, core::rotation_from_axis_angle(*a.axis, 0.4 * *a.angle_rad)), o);
  EXPECT_EQ(f0.camera.view_projection(), f1.camera.view_projection());
}

/// The reserve is the layout of the still's panel, or of a frame's with its widest extras: it must hold the real panel
/// (still and animation frames, φ = 0 and φ = π, every corner, other sizes and scales).
TEST(PanelAwareFraming, TheReserveHoldsTheRealPanel) {
  const Eigen::Vector3d v0(1.0, 0.6, 0.3), w = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  const core::RotationAnalysis rotations[] = {
      testing::reference_analysis(), core::analyze(Eigen::Matrix3d::Identity(), v0),
      core::analyze(core::rotation_from_axis_angle(w, M_PI), v0),
      core::analyze(core::rotation_from_axis_angle(Eigen::Vector3d(-0.8, 0.2, -0.5).normalized(), 3.0), v0)};
  figure::PanelExtras animated;  // a frame with everything: A(t), a compared path, a long caption
  animated.t = 0.35;
  animated.angle_t_rad = 0.6;
  animated.frame_index = 7;
  animated.frame_count = 48;
  animated.pose = testing::reference_matrix();
  animated.progress = 0.35;
  animated.stage_starts = {0.0, 0.3, 0.6};
  animated.path_name = "geodesic";
  animated.compare_angle_rad = 0.7;
  animated.compare_name = "Cayley";
  animated.caption = std::string(figure::kMaxCaptionChars, 'm');  // wide letters: two lines
  const figure::PanelExtras extras[] = {{}, animated};
  const std::vector<Case> all = cases();
  for (std::size_t i = 0; i < all.size(); ++i)
    for (const core::RotationAnalysis& a : rotations)
      for (const figure::PanelExtras& x : extras) {
        const Case& c = all[i];
        // Content changes the panel's size, the case its place and scale: every content on
        // the default case, the widest content (the reference, animated) on the others.
        if (i != 0 && (&a != &rotations[0] || &x != &extras[1])) continue;
        figure::FigureInput in = figure::figure_input(a, testing::reference_matrix());
        if (x.animated()) in.motion = figure::FigureMotion{0.6f, glm::mat3(1.0f), "Cayley"};
        // The figure of a frame reserves for the frame's panel (FigureInput::motion): the
        // panel drawn with it, whatever its extras, lies inside its reserve.
        const figure::Figure fig = renderer().build(in, c.options);
        if (!fig.panel_reserve) continue;  // left out where not even a compact row fits
        image::Image img;
        renderer().render_figure_into(img, fig, overlay().pass(a, c.options, x));
        const auto& panel = overlay().last_report().panel;
        ASSERT_TRUE(panel.has_value()) << c.name;
        const std::optional<figure::PixelRect> r = fig.panel_reserve;
        EXPECT_LE(r->min.x, panel->min.x) << c.name;
        EXPECT_LE(r->min.y, panel->min.y) << c.name;
        EXPECT_GE(r->max.x, panel->max.x) << c.name << " panel " << panel->max.x - panel->min.x << " wide";
        EXPECT_GE(r->max.y, panel->max.y) << c.name << " panel " << panel->max.y - panel->min.y << " tall";
      }
}

}  // namespace
}  // namespace rotviz::render
