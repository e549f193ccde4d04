// SPDX-License-Identifier: MIT
/// The panel's sections chosen by a scene (OverlayOptions::rows, `[overlay] rows`): the default is
/// the general set as before, and the notes' sections print identities whose numbers are
/// computed from the rotation — checked here against core's values and against each other.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/render/figure/panel.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

std::string joined(const std::vector<Span>& spans) {
  std::string s;
  for (const Span& x : spans) s += x.text;
  return s;
}
/// Every row, a group's rows in place, as "lead | value" (a matrix as its name and rows).
std::vector<std::string> lines(const PanelContent& p) {
  std::vector<std::string> out;
  const auto one = [&](const PanelRow& r) {
    std::string s = joined(r.lead);
    if (r.kind == PanelRow::Kind::matrix)
      for (const std::string& m : r.matrix) s += " [" + m + "]";
    if (!r.value.empty()) s += " | " + joined(r.value);
    out.push_back(s);
  };
  for (const PanelRow& r : p.rows) {
    if (r.kind == PanelRow::Kind::group)
      for (const PanelRow& g : r.group) one(g);
    else if (r.kind == PanelRow::Kind::field || r.kind == PanelRow::Kind::matrix)
      one(r);
  }
  return out;
}
const PanelRow* row_named(const PanelContent& p, const std::string& name) {
  for (const PanelRow& r : p.rows)
    if (!r.lead.empty() && r.lead[0].text == name) return &r;
  return nullptr;
}
/// The numbers of "( 0.123, −0.456,  0.789)" (typographic minus).
std::vector<double> numbers_of(std::string s) {
  std::string ascii;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 3, "−") == 0) ascii += '-', i += 2;
    else ascii += (s[i] == '(' || s[i] == ')' || s[i] == ',') ? ' ' : s[i];
  }
  std::vector<double> out;
  std::size_t pos = 0;
  while (pos < ascii.size()) {
    std::size_t used = 0;
    try {
      out.push_back(std::stod(ascii.substr(pos), &used));
    } catch (...) {
      break;
    }
    pos += used;
  }
  return out;
}
OverlayOptions rows(std::vector<PanelSection> r) {
  OverlayOptions o;
  o.rows = std::move(r);
  return o;
}

TEST(PanelRows, TheDefaultIsTheGeneralSetInItsOrder) {
  const auto a = testing::reference_analysis();
  const OverlayOptions general =
      rows({PanelSection::matrix, PanelSection::angle_axis, PanelSection::gibbs, PanelSection::residual});
  EXPECT_EQ(OverlayOptions{}.rows, general.rows);
  const PanelContent p = build_panel(a), q = build_panel(a, {}, general);
  EXPECT_EQ(lines(p), lines(q));
  ASSERT_EQ(p.rows.size(), q.rows.size());  // the same gaps too
  for (std::size_t i = 0; i < p.rows.size(); ++i) EXPECT_EQ(p.rows[i].kind, q.rows[i].kind) << i;
  EXPECT_EQ(p.column_names, q.column_names);
}

TEST(PanelRows, SectionsComeInTheGivenOrderAndOthersAreLeftOut) {
  const PanelContent p = build_panel(testing::reference_analysis(), {}, rows({PanelSection::gibbs, PanelSection::matrix}));
  const auto l = lines(p);
  ASSERT_GE(l.size(), 2u);
  EXPECT_EQ(l[0].rfind("b | ", 0), 0u) << l[0];
  EXPECT_EQ(row_named(p, "φ"), nullptr);
  EXPECT_EQ(row_named(p, "‖d⁻ − B d⁺‖"), nullptr);
  EXPECT_NE(row_named(p, "A"), nullptr);
}

TEST(PanelRows, RhombusSectionPrintsTheIdentitiesOfSection2WithTheirNumbers) {
  const auto a = testing::reference_analysis();
  const PanelContent p = build_panel(a, {}, rows({PanelSection::rhombus}));
  ASSERT_TRUE(a.rhombus && a.cayley_matrix);
  const PanelRow* d_minus = row_named(p, "d⁻");
  const PanelRow* b_d_plus = row_named(p, "B d⁺");
  ASSERT_NE(d_minus, nullptr);
  ASSERT_NE(b_d_plus, nullptr);
  // B d⁺ is computed (B times d⁺), and prints as d⁻: eq. (1).
  EXPECT_EQ(b_d_plus->value[0].text, d_minus->value[0].text);
  EXPECT_EQ(b_d_plus->value[1].text, "= d⁻");
  const auto dm = numbers_of(d_minus->value[0].text);
  ASSERT_EQ(dm.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(dm[static_cast<std::size_t>(k)], a.rhombus->d_minus[k], 5e-4);
  // d⁺ · d⁻ is a residual of 1e-16 size, printed with its exponent.
  const PanelRow* dot = row_named(p, "d⁺ · d⁻");
  ASSERT_NE(dot, nullptr);
  EXPECT_LT(std::abs(a.rhombus->d_plus.dot(a.rhombus->d_minus)), 1e-12);
  const std::string dot_text = joined(dot->value);
  EXPECT_TRUE(dot_text == "0" || dot_text.find("× 10") != std::string::npos) << dot_text;
  // |v₀| = |v₁|: both numbers, equal.
  const PanelRow* norms = row_named(p, "|v₀|, |v₁|");
  ASSERT_NE(norms, nullptr);
  ASSERT_EQ(norms->value.size(), 3u);
  EXPECT_EQ(norms->value[0].text, norms->value[2].text);
  EXPECT_NEAR(std::stod(norms->value[0].text), a.rhombus->v0.norm(), 1e-4);
}

TEST(PanelRows, RhombusSectionWithoutAPointOrAtAHalfTurnSaysWhy) {
  const PanelContent none = build_panel(core::analyze(testing::reference_matrix()), {}, rows({PanelSection::rhombus}));
  EXPECT_EQ(lines(none), std::vector<std::string>{"d⁺ ⊥ d⁻ | no point v₀ given"});
  const Eigen::Vector3d w = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  const auto half = core::analyze(core::rotation_from_axis_angle(w, M_PI), Eigen::Vector3d(1.0, 0.6, 0.3));
  ASSERT_FALSE(half.cayley_matrix);  // really the φ = π branch
  const PanelContent p = build_panel(half, {}, rows({PanelSection::rhombus}));
  EXPECT_EQ(joined(row_named(p, "B d⁺")->value), "B does not exist at φ = π");
}

TEST(PanelRows, EigenvectorsSectionPrintsCoreBasisAndTheEigenvectorsOfLambda23) {
  const auto a = testing::reference_analysis();
  const PanelContent p = build_panel(a, {}, rows({PanelSection::eigenvectors}));
  const auto c2 = numbers_of(row_named(p, "c₂")->value[0].text), c3 = numbers_of(row_named(p, "c₃")->value[0].text);
  ASSERT_EQ(c2.size(), 3u);
  ASSERT_EQ(c3.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(c2[static_cast<std::size_t>(k)], (*a.c2)[k], 5e-4);
    EXPECT_NEAR(c3[static_cast<std::size_t>(k)], (*a.c3)[k], 5e-4);
  }
  const auto l = lines(p);
  EXPECT_NE(std::find(l.begin(), l.end(), "c₂ − j c₃eigenvector of λ₂ = ejφ"), l.end());
  EXPECT_NE(std::find(l.begin(), l.end(), "c₂ + j c₃eigenvector of λ₃ = e−jφ"), l.end());
  const PanelContent id = build_panel(core::analyze(Eigen::Matrix3d::Identity()), {}, rows({PanelSection::eigenvectors}));
  EXPECT_EQ(lines(id), std::vector<std::string>{"c₂ | D is not determined at φ = 0"});
}

TEST(PanelRows, EulerSectionPrintsTheGivenAnglesAndTheirProduct) {
  OverlayOptions o = rows({PanelSection::euler, PanelSection::angle_axis});
  const auto a = testing::reference_analysis();
  EXPECT_EQ(lines(build_panel(a, {}, o))[0], "Euler | the rotation was not given as Euler angles");
  o.euler = GivenEulerAngles{"ZYX", {60.0, 30.0, 20.000000000000004}};
  const PanelContent p = build_panel(a, {}, o);
  EXPECT_EQ(joined(row_named(p, "Euler")->value), "ZYX = (60°, 30°, 20°)intrinsic");
  EXPECT_EQ(lines(p)[1], "A = Rz(60°) Ry(30°) Rx(20°)");  // intrinsic: A = R_Z(α) R_Y(β) R_X(γ)
  EXPECT_EQ(lines(p)[2].rfind("φ | ", 0), 0u);  // the axis-angle right after
  o.euler = GivenEulerAngles{"zyx", {60.0, -30.5, 20.0}};
  const PanelContent q = build_panel(a, {}, o);
  EXPECT_EQ(joined(row_named(q, "Euler")->value), "zyx = (60°, −30.5°, 20°)extrinsic");
  EXPECT_EQ(lines(q)[1], "A = Rx(20°) Ry(−30.5°) Rz(60°)");  // extrinsic: A = R_c(γ) R_b(β) R_a(α)
}

TEST(PanelRows, TanHalfSectionPrintsBothSidesOfSection4) {
  const auto a = testing::reference_analysis();
  const PanelContent p = build_panel(a, {}, rows({PanelSection::tan_half}));
  const double t = std::tan(*a.angle_rad / 2);
  EXPECT_NEAR(std::stod(row_named(p, "tan(φ/2)")->value[0].text), t, 1e-6);
  EXPECT_NEAR(std::stod(row_named(p, "|b|")->value[0].text), t, 1e-6);  // |b| = tan(φ/2)
  const auto l = lines(p);
  ASSERT_EQ(l.size(), 3u);
  // |v₁* − v₀*| / |v₁* + v₀*| = num / den = ratio: each number from the projections.
  const std::string prefix = "|v₁* − v₀*| / |v₁* + v₀*| = ";
  ASSERT_EQ(l[1].rfind(prefix, 0), 0u) << l[1];
  const auto nums = numbers_of(l[1].substr(prefix.size()));
  ASSERT_GE(nums.size(), 1u);
  const Eigen::Vector3d s0 = *a.rhombus->v0_star, s1 = *a.rhombus->v1_star;
  EXPECT_NEAR(nums[0], (s1 - s0).norm(), 1e-4);
  const std::string ratio = l[1].substr(l[1].rfind(" = ") + 3);
  EXPECT_NEAR(std::stod(ratio), t, 1e-6);

  // On the axis the ratio does not exist: core's reason is printed. At φ = π tan(φ/2) is infinite.
  const Eigen::Vector3d w = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  const PanelContent on_axis = build_panel(core::analyze(testing::reference_matrix(), w), {}, rows({PanelSection::tan_half}));
  EXPECT_NE(lines(on_axis)[1].find("lies on the rotation axis"), std::string::npos) << lines(on_axis)[1];
  const PanelContent half = build_panel(core::analyze(core::rotation_from_axis_angle(w, M_PI), Eigen::Vector3d(1, 0.6, 0.3)),
                                        {}, rows({PanelSection::tan_half}));
  EXPECT_EQ(lines(half)[0], "tan(φ/2) | ∞ at φ = π");
}

TEST(PanelRows, ANonRotationGetsItsMatrixWhateverTheRows) {
  Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity();
  mirror(2, 2) = -1;
  const PanelContent p = build_panel(core::analyze(mirror), {}, rows({PanelSection::tan_half}));
  EXPECT_NE(row_named(p, "A"), nullptr);
  EXPECT_EQ(lines(p).back(), "not a rotation");
  EXPECT_EQ(row_named(p, "tan(φ/2)"), nullptr);
}

TEST(PanelRows, EveryLiteralIsAPanelWord) {
  // A literal the panel prints must be in panel_words (the overlay's font is built from them);
  // here: every new section's names and notes.
  const auto& words = panel_words();
  for (const char* w : {"d⁺ · d⁻", "|v₀|, |v₁|", "B d⁺", "c₂ − j c₃", "Euler", "tan(φ/2)", "|v₁* − v₀*| / |v₁* + v₀*|",
                        "|b|", "∞ at φ = π", "eigenvector of λ₂ = e", "|c₂ × c₃ − ω|"})
    EXPECT_NE(std::find(words.begin(), words.end(), std::string_view(w)), words.end()) << w;
}


// Issue 22: the panel names nothing the figure lacks. The §1 figure (spherical_displacement:
// no axis, arc, d⁺ or d⁻) keeps A, det A and ‖AᵀA − I‖ only; b, B and ‖d⁻ − B d⁺‖ go.
TEST(PanelRows, RowsFitWhatTheFigureDraws) {
  const auto a = testing::reference_analysis();
  FigureOptions o;
  const auto has = [](const PanelContent& p, const std::string& line) {
    for (const std::string& l : lines(p))
      if (l.rfind(line, 0) == 0) return true;
    return false;
  };
  EXPECT_EQ(fitted_sections(o), o.overlay.rows);  // everything drawn: every row of the default
  EXPECT_TRUE(has(build_panel(a, {}, o), "‖d⁻ − B d⁺‖"));
  o.show.d_plus = o.show.d_minus = false;
  EXPECT_EQ(fitted_sections(o), (std::vector<PanelSection>{PanelSection::matrix, PanelSection::angle_axis, PanelSection::gibbs}));
  const PanelContent no_diagonals = build_panel(a, {}, o);
  EXPECT_FALSE(has(no_diagonals, "‖d⁻ − B d⁺‖"));
  EXPECT_TRUE(has(no_diagonals, "b |"));  // b = tan(φ/2) ω: along the drawn axis
  o.show.axis = o.show.arc = false;
  EXPECT_EQ(fitted_sections(o), std::vector<PanelSection>{PanelSection::matrix});
  const PanelContent section1 = build_panel(a, {}, o);
  for (const char* gone : {"b |", "B [", "‖d⁻ − B d⁺‖", "φ |", "ω |"}) EXPECT_FALSE(has(section1, gone)) << gone;
  EXPECT_TRUE(has(section1, "A ["));
  EXPECT_TRUE(has(section1, "det A |"));
  // §4 without projections: tan_half goes, what remains stays in the scene's order.
  o = FigureOptions{};
  o.overlay.rows = {PanelSection::angle_axis, PanelSection::tan_half, PanelSection::gibbs};
  o.show.projections = false;
  EXPECT_EQ(fitted_sections(o), (std::vector<PanelSection>{PanelSection::angle_axis, PanelSection::gibbs}));
  // A section named alone that the figure lacks stays: the panel is never empty.
  o.overlay.rows = {PanelSection::tan_half};
  EXPECT_EQ(fitted_sections(o), std::vector<PanelSection>{PanelSection::tan_half});
}

}  // namespace
}  // namespace rotviz::render::figure
