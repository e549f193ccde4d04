// SPDX-License-Identifier: MIT
/// The panel laid out once (rotviz/render/figure/panel_layout.hpp): set in the label font with
/// italic letters and upright digits, numbers of a matrix right-aligned in their columns, every
/// glyph inside the box, and the forms (columns, compact) smaller where they should be.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/panel_layout.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

PanelContent reference_panel() { return build_panel(testing::reference_analysis()); }

const GlyphRun* run_with_source(const PanelLayout& l, const std::string& source) {
  for (const GlyphRun& r : l.runs)
    if (r.source == source) return &r;
  return nullptr;
}

TEST(PanelLayout, MathInTheLabelFontItalicLettersUprightDigits) {
  const PanelLayout l = layout_panel(reference_panel(), PanelStyle{});
  ASSERT_FALSE(l.runs.empty());
  const GlyphRun* a = run_with_source(l, "A");
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->face, LabelFace::italic);
  const GlyphRun* phi = run_with_source(l, "φ");
  ASSERT_NE(phi, nullptr);
  EXPECT_EQ(phi->face, LabelFace::italic);
  const auto det = std::find_if(l.runs.begin(), l.runs.end(), [](const GlyphRun& r) { return r.source.rfind("det", 0) == 0; });
  ASSERT_NE(det, l.runs.end());
  EXPECT_EQ(det->face, LabelFace::upright);  // a word, upright
  bool digits = false;
  for (const GlyphRun& r : l.runs)
    if (r.source.find("0.") != std::string::npos) {
      EXPECT_EQ(r.face, LabelFace::upright) << r.source;
      digits = true;
    }
  EXPECT_TRUE(digits);
  // λ₁'s subscript is a script run, smaller and below the baseline.
  const GlyphRun* sub = run_with_source(l, "₁");
  ASSERT_NE(sub, nullptr);
  EXPECT_TRUE(sub->script);
  EXPECT_LT(sub->size_px, PanelStyle{}.em_px);
}

TEST(PanelLayout, EveryGlyphInsideTheBoxOnWholePixels) {
  for (const int columns : {1, 2, 3}) {
    PanelStyle st;
    st.columns = columns;
    const PanelLayout l = layout_panel(reference_panel(), st);
    ASSERT_GE(l.paths.size(), 2u);
    EXPECT_TRUE(l.paths[0].filled);  // the box's fill, first
    for (const GlyphRun& r : l.runs) {
      EXPECT_EQ(r.origin, glm::round(r.origin)) << r.source;
      EXPECT_GE(r.origin.x, 0.0f) << r.source;
      EXPECT_LE(r.origin.x + r.advance, l.size.x + 0.5f) << r.source << " in " << columns << " columns";
      EXPECT_GT(r.origin.y - 0.8f * r.size_px, 0.0f) << r.source;
      EXPECT_LT(r.origin.y, l.size.y) << r.source;
      EXPECT_EQ(r.x.size(), r.text.size() - std::count_if(r.text.begin(), r.text.end(), [](char c) { return (c & 0xC0) == 0x80; }));
      EXPECT_TRUE(std::is_sorted(r.x.begin(), r.x.end())) << r.source;
    }
    for (const PanelPath& p : l.paths)
      for (const glm::vec2 q : p.points) {
        EXPECT_GE(q.x, -0.5f);
        EXPECT_LE(q.x, l.size.x + 0.5f);
        EXPECT_LE(q.y, l.size.y + 0.5f);
      }
  }
}

TEST(PanelLayout, MatrixEntriesRightAlignedInTheirColumns) {
  const PanelLayout l = layout_panel(reference_panel(), PanelStyle{});
  // A's nine entries are the first nine number runs (with a "." in them): three rows of three.
  std::vector<const GlyphRun*> entries;
  for (const GlyphRun& r : l.runs)
    if (r.source.find('.') != std::string::npos && entries.size() < 9) entries.push_back(&r);
  ASSERT_EQ(entries.size(), 9u);
  for (int c = 0; c < 3; ++c) {
    const auto right = [&](int row) {
      const GlyphRun* r = entries[static_cast<std::size_t>(row * 3 + c)];
      return r->origin.x + r->advance;
    };
    EXPECT_NEAR(right(0), right(1), 1.0f) << "column " << c;
    EXPECT_NEAR(right(1), right(2), 1.0f) << "column " << c;
  }
  for (int row = 0; row < 3; ++row)  // and on one baseline per row
    EXPECT_EQ(entries[static_cast<std::size_t>(row * 3)]->origin.y, entries[static_cast<std::size_t>(row * 3 + 2)]->origin.y);
}

TEST(PanelLayout, ColumnsMakeAStripAndCompactIsSmaller) {
  const PanelContent c = reference_panel();
  PanelStyle st;
  const glm::vec2 one = layout_panel(c, st).size;
  st.columns = 2;
  const glm::vec2 two = layout_panel(c, st).size;
  st.columns = 3;
  const glm::vec2 three = layout_panel(c, st).size;
  EXPECT_LT(two.y, 0.75f * one.y);
  EXPECT_GT(two.x, one.x);
  EXPECT_LE(three.y, two.y);
  st.columns = 1;
  st.compact = true;
  const PanelLayout compact = layout_panel(c, st);
  EXPECT_LT(compact.size.x * compact.size.y, 0.6f * one.x * one.y);
  EXPECT_NE(run_with_source(compact, "A"), nullptr);
  EXPECT_NE(run_with_source(compact, "ω"), nullptr);
  EXPECT_EQ(run_with_source(compact, "λ"), nullptr);  // λ rows are not essential
  st.max_rows = 1;
  const PanelLayout one_row = layout_panel(c, st);
  EXPECT_EQ(run_with_source(one_row, "ω"), nullptr);
  EXPECT_NE(run_with_source(one_row, "A"), nullptr);
}

TEST(PanelLayout, ChooseTheLargestStyleThatFits) {
  const PanelContent c = reference_panel();
  const PanelStyle base;
  // Everything fits: the largest text, one column.
  const auto big = choose_panel_style(c, base, 18.0f, 11.0f, [](glm::vec2, float) { return true; });
  ASSERT_TRUE(big);
  EXPECT_EQ(big->em_px, 18.0f);
  EXPECT_EQ(big->columns, 1);
  EXPECT_FALSE(big->compact);
  // A short strip only: more columns.
  const float one_h = layout_panel(c, PanelStyle{}).size.y;
  const auto strip = choose_panel_style(c, base, 15.0f, 15.0f, [&](glm::vec2 s, float) { return s.y < 0.7f * one_h; });
  ASSERT_TRUE(strip);
  EXPECT_GE(strip->columns, 2);
  // Tiny room: the compact form at the smallest size.
  const auto tiny = choose_panel_style(c, base, 15.0f, 11.0f, [](glm::vec2 s, float) { return s.x * s.y < 14000.0f; });
  ASSERT_TRUE(tiny);
  EXPECT_TRUE(tiny->compact);
  EXPECT_EQ(tiny->em_px, 11.0f);
  EXPECT_LT(layout_panel(c, *tiny).size.x * layout_panel(c, *tiny).size.y, 14000.0f);
  // No room at all: no panel.
  EXPECT_FALSE(choose_panel_style(c, base, 15.0f, 11.0f, [](glm::vec2, float) { return false; }));
}

TEST(PanelLayout, PanelSharesOfTheImageAndTheFigureBesideIt) {
  // The placement keeps the panel within its share of the image and a square figure's room.
  for (const auto [w, h] : std::vector<std::pair<int, int>>{{1280, 720}, {1024, 1024}, {480, 270}, {400, 1200}, {1920, 1080}}) {
    FigureOptions o;
    o.output.width = w;
    o.output.height = h;
    const FigureInput in = figure_input(testing::reference_analysis(), testing::reference_matrix());
    const auto p = overlay_panel_placement(o, in);
    ASSERT_TRUE(p) << w << "x" << h;
    const PanelLayout l = layout_panel(build_panel(*in.analysis, {}, o), p->style);
    EXPECT_LE(l.size.x * l.size.y, panel_area_share(float(w), float(h)) * float(w) * float(h)) << w << "x" << h;
    EXPECT_LE(l.size.x + p->edge, p->box.width() + 0.5f) << w << "x" << h;
    EXPECT_LE(l.size.y + p->edge, p->box.height() + 0.5f) << w << "x" << h;
    EXPECT_GE(p->style.em_px, kMinTextPx);
  }
}

TEST(PanelLayout, CompactFrameKeepsTheFramesRowsFirst) {
  PanelExtras x;
  x.t = 0.25;
  x.angle_t_rad = 0.5;
  x.progress = 0.25;
  x.caption = "a caption the compact form leaves out";
  const PanelContent c = build_panel(testing::reference_analysis(), x);
  PanelStyle st;
  st.compact = true;
  st.max_rows = 2;  // t, φ(t): the frame's own rows before A, φ, ω of the still
  const PanelLayout l = layout_panel(c, st);
  EXPECT_NE(run_with_source(l, "t"), nullptr);
  EXPECT_EQ(run_with_source(l, "A"), nullptr);
  EXPECT_EQ(run_with_source(l, "ω"), nullptr);
  for (const GlyphRun& r : l.runs) EXPECT_EQ(r.source.find("caption"), std::string::npos);
}

}  // namespace
}  // namespace rotviz::render::figure
