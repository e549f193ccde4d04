// SPDX-License-Identifier: MIT
/// Alt text (rotviz/render/figure/alt_text.hpp): what it says follows the rotation, the point,
/// the elements shown and the panel's rows — each checked by changing one of them.

#include <gtest/gtest.h>

#include <string>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render::figure {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

/// What the backends draw of the still of `a` with `o`: its figure and its label layout.
DrawnFigure drawn(const core::RotationAnalysis& a, const FigureOptions& o) {
  const Figure fig = build_figure(figure_input(a, a.matrix), o, make_body(o.body));
  return drawn_figure(fig, lay_out_labels(fig));
}
std::string figure_alt_text(const core::RotationAnalysis& a, const FigureOptions& o) {
  return render::figure::figure_alt_text(a, o, drawn(a, o));
}

TEST(AltText, SaysTheRotationThePointAndTheElementsShown) {
  const std::string t = figure_alt_text(testing::reference_analysis(), FigureOptions{});
  EXPECT_TRUE(has(t, "A rotation by phi = 100° about the axis omega = (0.301, 0.501, 0.812)")) << t;
  EXPECT_TRUE(has(t, "v0 = (1, 0.6, 0.3)")) << t;
  EXPECT_TRUE(has(t, "the rhombus with sides v0 and v1")) << t;
  EXPECT_TRUE(has(t, "which are perpendicular")) << t;
  EXPECT_TRUE(has(t, "the invariant plane D")) << t;
  EXPECT_TRUE(has(t, "A panel lists the matrix A")) << t;
  EXPECT_FALSE(has(t, "ghost")) << t;  // not shown by default
  EXPECT_EQ(t.find('\n'), std::string::npos);  // one line
}

TEST(AltText, LeavesOutWhatIsNotShownOrDoesNotExist) {
  FigureOptions o;
  o.show.rhombus = o.show.d_plus = o.show.d_minus = false;
  o.show.ghost = true;
  o.overlay.enabled = false;
  const std::string t = figure_alt_text(testing::reference_analysis(), o);
  EXPECT_FALSE(has(t, "rhombus")) << t;
  EXPECT_FALSE(has(t, "its diagonals")) << t;
  EXPECT_FALSE(has(t, "the diagonal d")) << t;
  EXPECT_FALSE(has(t, "panel")) << t;
  EXPECT_TRUE(has(t, "ghost")) << t;
  // The identity: no axis, so neither the axis nor D nor the arc are there.
  const std::string id = figure_alt_text(core::analyze(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0.6, 0.3)), FigureOptions{});
  EXPECT_TRUE(has(id, "there is no axis")) << id;
  EXPECT_FALSE(has(id, "rotation axis omega")) << id;
  EXPECT_FALSE(has(id, "invariant plane")) << id;
}

TEST(AltText, NamesTheEulerAnglesAndThePanelsSectionsWithTheirNumbers) {
  FigureOptions o;
  o.overlay.euler = GivenEulerAngles{"ZYX", {60, 30, 20}};
  o.overlay.rows = {PanelSection::tan_half, PanelSection::rhombus};
  const auto a = testing::reference_analysis();
  const std::string t = figure_alt_text(a, o);
  EXPECT_TRUE(has(t, "given as ZYX Euler angles (60°, 30°, 20°)")) << t;
  EXPECT_TRUE(has(t, "tan(phi/2) = |v1* - v0*| / |v1* + v0*|")) << t;
  EXPECT_TRUE(has(t, "= 1.192 = |b|")) << t;  // tan(50°)
  EXPECT_TRUE(has(t, "|v0| = |v1| = 1.204")) << t;  // |(1, 0.6, 0.3)|
  EXPECT_FALSE(has(t, "the matrix A")) << t;
}

TEST(AltText, AnAnimationAndItsFramesSayHowTheBodyMoves) {
  const auto a = testing::reference_analysis();
  AnimationAltText m;
  m.frame_count = 60;
  m.path = "geodesic";
  m.stage_captions = {"one", "two"};
  const std::string whole = animation_alt_text(a, FigureOptions{}, m, drawn(a, FigureOptions{}));
  EXPECT_EQ(whole.rfind("An animation of 60 frames at 30 frames per second", 0), 0u) << whole;
  EXPECT_TRUE(has(whole, "In 2 steps: 1) one; 2) two.")) << whole;
  EXPECT_TRUE(has(whole, "The last frame: A rotation by phi = 100°")) << whole;
  PanelExtras f;
  f.frame_index = 29;
  f.t = 0.5;
  f.angle_t_rad = 50 * M_PI / 180;
  f.caption = "two";
  const std::string frame = frame_alt_text(a, FigureOptions{}, m, f, drawn(a, FigureOptions{}));
  EXPECT_EQ(frame.rfind("Frame 30 of 60 of an animation, t = 0.5: the body has turned by phi(t) = 50° of 100°", 0), 0u)
      << frame;
  EXPECT_TRUE(has(frame, "Step: two.")) << frame;
}

// Issue 22: the alt text says what the layout drew, not what the scene asked for. In the
// reference figure the opaque box holds C (its centre) and the arc φ: their labels are not drawn
// (reason "hidden"), so the text neither shows nor labels them, and says they are hidden.
TEST(AltText, TheReferenceDoesNotClaimWhatItsOpaqueBoxHides) {
  FigureOptions o = testing::reference_options();
  o.show.labels = o.show.fixed_point = true;
  const auto a = testing::reference_analysis();
  const Figure fig = build_figure(figure_input(a, a.matrix), o, make_body(o.body));
  const FigureLabels laid = lay_out_labels(fig);
  const DrawnFigure d = drawn_figure(fig, laid);
  for (std::size_t i = 0; i < fig.labels.size(); ++i) {  // the premise: C and φ are hidden, v₀ is drawn
    const std::string text = fig.labels[i].text;
    if (text == "C" || text == "φ") {
      EXPECT_STREQ(laid.labels[i].reason, "hidden") << text;
    }
    if (text == "v₀") {
      EXPECT_TRUE(laid.labels[i].drawn);
    }
  }
  const std::string t = render::figure::figure_alt_text(a, o, d);
  EXPECT_FALSE(has(t, "Shown: the body in its final pose (opaque); the fixed point C")) << t;
  EXPECT_FALSE(has(t, "the arc of the angle phi")) << t;
  EXPECT_TRUE(has(t, "Hidden inside or behind the opaque body, so not seen: the fixed point C and the arc phi.")) << t;
  const std::size_t labelled = t.find(" Labelled: ");
  ASSERT_NE(labelled, std::string::npos) << t;
  const std::string names = t.substr(labelled);
  EXPECT_TRUE(has(names, "v0") && has(names, "omega")) << t;
  EXPECT_FALSE(has(names, "phi") || has(names, " C")) << t;
  // The same figure seen through a glass box: C and φ are shown and labelled again.
  o.body.opacity = 0.4f;
  const std::string glass = figure_alt_text(a, o);
  EXPECT_TRUE(has(glass, "the fixed point C")) << glass;
  EXPECT_TRUE(has(glass, "the arc of the angle phi")) << glass;
  EXPECT_FALSE(has(glass, "Hidden")) << glass;
  EXPECT_TRUE(has(glass.substr(glass.find(" Labelled: ")), "phi")) << glass;
}

}  // namespace
}  // namespace rotviz::render::figure
