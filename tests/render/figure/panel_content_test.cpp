// SPDX-License-Identifier: MIT
/// The panel as content (rotviz/render/figure/panel.hpp), without fonts or GL: which rows a
/// rotation gets, what they say where a value does not exist, and the animation block.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

/// Every span of a row (lead, then value) joined, matrices as name + rows: what a reader sees.
std::string text_of(const PanelRow& r) {
  std::string s;
  for (const Span& x : r.lead) s += x.text;
  if (r.kind == PanelRow::Kind::matrix)
    for (const std::string& m : r.matrix) s += " [" + m + "]";
  if (!r.value.empty()) s += " |";
  for (const Span& x : r.value) s += (x.spaced ? "  " : "") + x.text;
  if (!r.note.empty()) s += " " + r.note;
  return s;
}
/// The rows flattened (a group's rows in place), each as text_of.
std::vector<std::string> lines(const PanelContent& p) {
  std::vector<std::string> out;
  for (const PanelRow& r : p.rows) {
    if (r.kind == PanelRow::Kind::group)
      for (const PanelRow& g : r.group) out.push_back(text_of(g));
    else if (r.kind == PanelRow::Kind::field || r.kind == PanelRow::Kind::matrix)
      out.push_back(text_of(r));
  }
  return out;
}
const PanelRow* row_named(const PanelContent& p, const std::string& name) {
  for (const PanelRow& r : p.rows) {
    if (r.kind == PanelRow::Kind::group)
      for (const PanelRow& g : r.group)
        if (!g.lead.empty() && g.lead[0].text == name) return &g;
    if (!r.lead.empty() && r.lead[0].text == name) return &r;
  }
  return nullptr;
}
bool mentions(const PanelContent& p, const std::string& needle) {
  for (const std::string& l : lines(p))
    if (l.find(needle) != std::string::npos) return true;
  return false;
}

TEST(PanelContent, OrdinaryRotationHasEveryValue) {
  const PanelContent p = build_panel(testing::reference_analysis());
  const std::vector<std::string> names{"A", "det A", "‖AᵀA − I‖", "φ", "ω", "λ₁", "λ₂, λ₃", "b", "B", "‖d⁻ − B d⁺‖"};
  std::vector<std::string> got;  // the row names in order, a group's rows in place
  for (const PanelRow& r : p.rows) {
    if (r.kind == PanelRow::Kind::group)
      for (const PanelRow& g : r.group) got.push_back(g.lead.at(0).text);
    else if (r.kind == PanelRow::Kind::field || r.kind == PanelRow::Kind::matrix)
      got.push_back(r.lead.at(0).text);
  }
  EXPECT_EQ(got, names);
  EXPECT_EQ(row_named(p, "φ")->value[0].text, "100.0000°");
  EXPECT_EQ(row_named(p, "φ")->value[2].text, "1.745329");
  EXPECT_EQ(row_named(p, "ω")->value.size(), 1u);  // no half-turn note
  const PanelRow* b = row_named(p, "b");
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(b->value[1].text, "= tan(φ/2) ω");
  EXPECT_TRUE(b->value[1].spaced);
  const PanelRow* B = row_named(p, "B");
  ASSERT_NE(B, nullptr);
  EXPECT_EQ(B->kind, PanelRow::Kind::matrix);
  EXPECT_EQ(B->note, "= (A − I)(A + I)⁻¹");
  // The eigenvalue circle stands beside φ, ω, λ₁, λ₂,₃, labelled at 100°.
  const auto group = std::find_if(p.rows.begin(), p.rows.end(), [](const PanelRow& r) { return r.kind == PanelRow::Kind::group; });
  ASSERT_NE(group, p.rows.end());
  EXPECT_EQ(group->group.size(), 4u);
  ASSERT_TRUE(group->circle.has_value());
  EXPECT_TRUE(group->circle->labelled());
  EXPECT_NEAR(group->circle->eigenvalues[1].imag(), std::sin(100.0 * M_PI / 180.0), 1e-12);
  // The residual ‖d⁻ − B d⁺‖ is a number (a point was given), as "× 10" with a raised exponent.
  const PanelRow* res = row_named(p, "‖d⁻ − B d⁺‖");
  ASSERT_NE(res, nullptr);
  EXPECT_EQ(res->value[0].style, SpanStyle::number);
  if (res->value.size() == 2) {
    EXPECT_EQ(res->value[1].style, SpanStyle::superscript);
  }
  EXPECT_FALSE(mentions(p, "do not exist"));
}

TEST(PanelContent, HalfTurnSaysWhatDoesNotExist) {
  const Eigen::Matrix3d half = core::rotation_from_axis_angle(Eigen::Vector3d(1, 1, 0).normalized(), M_PI);
  const PanelContent p = build_panel(core::analyze(half, Eigen::Vector3d(1.0, 0.5, 0.0)));
  EXPECT_EQ(row_named(p, "b"), nullptr);
  EXPECT_EQ(row_named(p, "B"), nullptr);
  const PanelRow* bB = row_named(p, "b, B");
  ASSERT_NE(bB, nullptr);
  EXPECT_EQ(bB->value.at(0).text, "do not exist at φ = π");
  EXPECT_EQ(bB->value.at(0).style, SpanStyle::note);
  const PanelRow* omega = row_named(p, "ω");
  ASSERT_EQ(omega->value.size(), 2u);
  EXPECT_EQ(omega->value[1].text, "  or −ω (half turn)");
  EXPECT_EQ(row_named(p, "‖d⁻ − B d⁺‖")->value.at(0).text, "B does not exist at φ = π");
  EXPECT_EQ(row_named(p, "φ")->value[0].text, "180.0000°");
}

TEST(PanelContent, IdentityHasNoAxisAndAReflectionIsNoRotation) {
  const PanelContent id = build_panel(core::analyze(Eigen::Matrix3d::Identity()));
  EXPECT_EQ(row_named(id, "ω")->value.at(0).text, "undefined at φ = 0 (every axis is fixed)");
  EXPECT_EQ(row_named(id, "λ₁")->value.size(), 1u);  // no "(axis ω)" when every vector is fixed
  EXPECT_EQ(row_named(id, "‖d⁻ − B d⁺‖")->value.at(0).text, "no point v₀ given");

  const Eigen::Matrix3d mirror = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const PanelContent r = build_panel(core::analyze(mirror));
  EXPECT_EQ(row_named(r, "det A")->value.at(0).text, "−1.000000");  // typographic minus
  ASSERT_FALSE(r.rows.empty());
  EXPECT_EQ(r.rows.back().lead.at(0).text, "not a rotation");
  EXPECT_EQ(row_named(r, "φ"), nullptr);
}

TEST(PanelContent, AnimationFramesAddTheirBlock) {
  PanelExtras x;
  x.t = 0.5;
  x.frame_index = 3;
  x.frame_count = 12;
  x.angle_t_rad = 0.25;
  x.path_name = "geodesic";
  x.progress = 1.5;  // clamped
  x.stage_starts = {0.0, 0.5};
  x.caption = "§2: the rhombus";
  const PanelContent still = build_panel(testing::reference_analysis());
  const PanelContent p = build_panel(testing::reference_analysis(), x);
  ASSERT_GT(p.rows.size(), still.rows.size());
  EXPECT_EQ(p.rows[still.rows.size()].kind, PanelRow::Kind::separator);
  const PanelRow& head = p.rows[still.rows.size() + 1];
  std::string s;
  for (const Span& sp : head.lead) s += sp.text;
  EXPECT_EQ(s, "t = 0.500   frame 3/11");
  EXPECT_EQ(row_named(p, "φ(t)")->value[0].text, "  14.324°");
  EXPECT_EQ(row_named(p, "φ(t)")->value[1].text, "  geodesic");
  ASSERT_EQ(p.rows.back().kind, PanelRow::Kind::timeline);
  EXPECT_EQ(p.rows.back().timeline->progress, 1.0);
  EXPECT_EQ(p.rows.back().timeline->caption, x.caption);
}

TEST(PanelContent, NumbersUseATypographicMinusAndNoNegativeZero) {
  EXPECT_EQ(format_fixed(-0.25, 0, 3), "−0.250");
  EXPECT_EQ(format_fixed(-0.0001, 0, 3), "0.000");
  EXPECT_EQ(format_fixed(1.5, 6, 3), " 1.500");
  // Every character a number prints is in kPanelNumberGlyphs (fonts rely on it).
  const std::string glyphs = kPanelNumberGlyphs;
  const PanelContent p = build_panel(testing::reference_analysis());
  for (const PanelRow& r : p.rows)
    for (const std::string& m : r.matrix)
      for (std::size_t i = 0; i < m.size(); ++i) {
        const unsigned char c = static_cast<unsigned char>(m[i]);
        if (c < 0x80) {
          EXPECT_NE(glyphs.find(static_cast<char>(c)), std::string::npos) << m;
        }
      }
}

}  // namespace
}  // namespace rotviz::render::figure
