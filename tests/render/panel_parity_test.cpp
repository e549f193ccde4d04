// SPDX-License-Identifier: MIT
/// The panel laid out once (issue 22): the PNG's overlay and the vector backend receive the same
/// layout of the same figure — every glyph run (text, font file, size, origin, each glyph's x,
/// colour) and every path — so PNG and PDF agree by construction; and the PNG shows ink where
/// the layout puts glyphs.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"
#include "rotviz/render/vector/panel.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

gl::Renderer& renderer() { return testing::shared_renderer(); }
gl::Overlay& overlay() { return testing::shared_overlay(); }

void expect_same(const figure::PanelLayout& png, const figure::PanelLayout& vec, const std::string& what) {
  EXPECT_EQ(png.origin, vec.origin) << what;
  EXPECT_EQ(png.size, vec.size) << what;
  ASSERT_EQ(png.runs.size(), vec.runs.size()) << what;
  for (std::size_t i = 0; i < png.runs.size(); ++i) {
    const figure::GlyphRun &a = png.runs[i], &b = vec.runs[i];
    EXPECT_EQ(a.text, b.text) << what;
    EXPECT_EQ(a.file, b.file) << what << " " << a.text;
    EXPECT_EQ(a.size_px, b.size_px) << what << " " << a.text;
    EXPECT_EQ(a.origin, b.origin) << what << " " << a.text;
    EXPECT_EQ(a.x, b.x) << what << " " << a.text;
    EXPECT_EQ(a.color, b.color) << what << " " << a.text;
  }
  ASSERT_EQ(png.paths.size(), vec.paths.size()) << what;
  for (std::size_t i = 1; i < png.paths.size(); ++i) {  // [0]: the box, blended over the page in vector
    EXPECT_EQ(png.paths[i].points, vec.paths[i].points) << what << " path " << i;
    EXPECT_EQ(png.paths[i].color, vec.paths[i].color) << what << " path " << i;
  }
  EXPECT_EQ(png.paths[0].points, vec.paths[0].points) << what;
}

TEST(PanelParity, BothBackendsReceiveTheSameLayout) {
  const core::RotationAnalysis a = testing::reference_analysis();
  figure::PanelExtras frame;
  frame.t = 0.4;
  frame.angle_t_rad = 0.7;
  frame.frame_index = 12;
  frame.frame_count = 60;
  frame.pose = testing::reference_matrix();
  frame.progress = 0.4;
  frame.caption = "§2: the rhombus of v₀, v₁; d⁻ ⊥ d⁺";
  for (const auto [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {1024, 1024}, {480, 270}})
    for (const figure::Theme theme : {figure::Theme::light, figure::Theme::dark})
      for (const figure::PanelExtras& x : {figure::PanelExtras{}, frame}) {
        figure::FigureOptions o;
        o.output.width = w;
        o.output.height = h;
        o.style.theme = theme;
        const std::string what = std::to_string(w) + "x" + std::to_string(h) + (theme == figure::Theme::dark ? " dark" : " light") +
                                 (x.animated() ? " frame" : " still");
        figure::FigureInput in = figure::figure_input(a, testing::reference_matrix());
        const figure::Figure fig = renderer().build(in, o);
        ASSERT_TRUE(fig.panel_style.has_value()) << what;
        image::Image img;
        renderer().render_figure_into(img, fig, overlay().pass(a, o, x));
        const gl::OverlayReport& r = overlay().last_report();
        ASSERT_TRUE(r.panel_layout.has_value()) << what;
        vector::DrawList list = vector::hidden_surface_removal(vector::vector_scene(fig));
        vector::add_panel(list, fig, figure::build_panel(a, x, o));
        ASSERT_TRUE(list.panel_layout.has_value()) << what;
        expect_same(*r.panel_layout, *list.panel_layout, what);
        // The PNG has ink where the layout put the first glyph of A's first entry.
        const figure::GlyphRun& g = r.panel_layout->runs.front();
        const int gx = static_cast<int>(g.origin.x + 2), gy = static_cast<int>(g.origin.y - 0.3f * g.size_px);
        bool ink = false;
        for (int dx = 0; dx < static_cast<int>(g.advance) && !ink; ++dx) {
          const std::uint8_t* p = img.pixel(gx - 2 + dx, gy);
          const glm::vec3 c(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f);
          ink = glm::length(c - glm::vec3(r.panel_layout->colors.text)) < 0.45f;
        }
        EXPECT_TRUE(ink) << what << ": no ink of \"" << g.text << "\" at " << gx << "," << gy;
      }
}

}  // namespace
}  // namespace rotviz::render
