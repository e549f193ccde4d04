// SPDX-License-Identifier: MIT
/// The label layout laid out once (rotviz/render/figure/label_layout.hpp): what the PNG's overlay
/// stamped and what the vector files draw are the same layout — boxes, glyph runs at the same
/// baseline origins in the same font files, halos, leaders — so PNG and PDF agree by construction.

#include <gtest/gtest.h>

#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "tests/render/figure_fixtures.hpp"
#include "tests/render/shared_gl.hpp"

namespace rotviz::render {
namespace {

struct Case {
  int width, height;
  figure::Theme theme;
  figure::VectorDecoration decoration;
};

class BothBackends : public ::testing::TestWithParam<Case> {};

TEST_P(BothBackends, ReceiveTheSameLabelLayout) {
  const Case c = GetParam();
  const auto a = testing::reference_analysis();
  figure::FigureOptions o;
  o.output.width = c.width;
  o.output.height = c.height;
  o.style.theme = c.theme;
  o.style.vector_decoration = c.decoration;
  o.show.d_plus = o.show.d_minus = o.show.rhombus = o.show.projections = o.show.arc = o.show.eigenbasis = true;
  gl::Renderer& gl = testing::shared_renderer();
  gl::Overlay& overlay = testing::shared_overlay();
  gl.render(a, o, testing::reference_matrix(), overlay.pass(a, o));
  const figure::FigureLabels& png = overlay.last_report().label_layout;

  const figure::Figure fig = gl.build(figure::figure_input(a, testing::reference_matrix()), o);
  ASSERT_EQ(png.labels.size(), fig.labels.size());
  const vector::VectorScene pdf = vector::vector_scene(fig);
  std::size_t drawn = 0, runs = 0;
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {
    const figure::LaidOutLabel& l = png.labels[i];
    SCOPED_TRACE(fig.labels[i].text);
    // The PNG reports each label's box where it stamped it, or an empty one.
    EXPECT_EQ(overlay.last_report().labels.at(i).min, l.drawn ? l.box.min : glm::vec2(0.0f));
    if (!l.drawn) {
      EXPECT_NE(l.reason, nullptr);
      continue;
    }
    ASSERT_LT(drawn, pdf.labels.size());
    const vector::Label& v = pdf.labels[drawn++];
    EXPECT_EQ(v.text, fig.labels[i].text);
    EXPECT_EQ(v.box_min, l.box.min);
    EXPECT_EQ(v.box_max, l.box.max);
    EXPECT_EQ(v.origin, l.baseline);
    EXPECT_EQ(v.color, l.ink);
    EXPECT_EQ(v.halo_color, l.halo);
    EXPECT_EQ(v.halo_px, l.halo_px);
    ASSERT_EQ(v.pieces.size(), l.runs.size());
    for (std::size_t k = 0; k < l.runs.size(); ++k) {
      EXPECT_EQ(v.pieces[k].text, l.runs[k].text);
      EXPECT_EQ(v.pieces[k].file, l.runs[k].file);
      EXPECT_EQ(v.pieces[k].origin, l.runs[k].origin);
      EXPECT_EQ(v.pieces[k].size_px, l.runs[k].size_px);
      ++runs;
    }
    // The leader (no halo, its own neutral colour) and the arrows over vectors, as strokes.
    std::size_t leaders = 0, marks = 0;
    for (const vector::TextStroke& s : v.strokes) {
      if (s.leader) {
        ++leaders;
        ASSERT_TRUE(l.leader.has_value());
        EXPECT_EQ(s.a, l.leader->a);
        EXPECT_EQ(s.b, l.leader->b);
        EXPECT_EQ(s.halo_px, 0.0f);
        EXPECT_EQ(s.color, l.leader_color);
        EXPECT_NE(glm::vec3(l.leader_color), glm::vec3(l.ink)) << "a leader in its element's colour";
      } else {
        ASSERT_LT(marks, l.marks.size());
        EXPECT_EQ(s.a, l.marks[marks].a);
        EXPECT_EQ(s.b, l.marks[marks].b);
        ++marks;
      }
    }
    EXPECT_EQ(leaders, l.leader ? 1u : 0u);
    EXPECT_EQ(marks, l.marks.size());
  }
  EXPECT_EQ(drawn, pdf.labels.size());
  EXPECT_GE(drawn, 6u);
  EXPECT_GE(runs, drawn);
  // Every run the layout gave was stamped by the PNG, in order.
  std::vector<std::string> stamped;
  for (const gl::PrintedText& t : overlay.last_report().texts)
    if (t.font == gl::OverlayFont::label || t.font == gl::OverlayFont::label_upright || t.font == gl::OverlayFont::label_bold ||
        t.font == gl::OverlayFont::label_script)
      stamped.push_back(t.text);
  std::vector<std::string> given;
  for (const figure::LaidOutLabel& l : png.labels)
    for (const figure::LabelGlyphRun& r : l.runs) given.push_back(r.text);
  EXPECT_EQ(stamped, given);
}

INSTANTIATE_TEST_SUITE_P(Sizes, BothBackends,
                         ::testing::Values(Case{1280, 720, figure::Theme::light, figure::VectorDecoration::plain},
                                           Case{1024, 1024, figure::Theme::dark, figure::VectorDecoration::arrow},
                                           Case{480, 270, figure::Theme::light, figure::VectorDecoration::bold}));

TEST(LabelLayout, HalosTakeTheColourBehindTheLabelAsFarAsTheInkAllows) {
  // Over the page: the page's colour. Over a body: a colour between the body's and the page's,
  // never darker than the ink allows (7:1 against the label's ink).
  const auto a = testing::reference_analysis();
  figure::FigureOptions o;
  o.output.width = 1280;
  o.output.height = 720;
  const figure::Figure fig = testing::shared_renderer().build(figure::figure_input(a, testing::reference_matrix()), o);
  const figure::FigureLabels laid = figure::lay_out_labels(fig);
  int over_page = 0, over_body = 0;
  for (std::size_t i = 0; i < laid.labels.size(); ++i) {
    const figure::LaidOutLabel& l = laid.labels[i];
    if (!l.drawn) continue;
    const glm::vec3 behind = figure::label_background(fig, l.box);
    EXPECT_GE(figure::contrast_ratio(glm::vec3(l.halo), fig.labels[i].color), figure::kHaloInkContrast - 0.05) << fig.labels[i].text;
    if (behind == fig.palette.background) {
      ++over_page;
      EXPECT_EQ(glm::vec3(l.halo), fig.palette.background) << fig.labels[i].text;
    } else {
      ++over_body;
      EXPECT_NE(glm::vec3(l.halo), fig.palette.background) << fig.labels[i].text << ": a sticker of the page's colour";
    }
  }
  EXPECT_GT(over_page + over_body, 3);
}

}  // namespace
}  // namespace rotviz::render
