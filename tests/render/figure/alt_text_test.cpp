// SPDX-License-Identifier: MIT
/// Alt text (rotviz/render/figure/alt_text.hpp): what it says follows the rotation, the point,
/// the elements shown and the panel's rows — each checked by changing one of them.

#include <gtest/gtest.h>

#include <string>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/axis_angle.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "tests/render/figure_fixtures.hpp"

namespace rotviz::render {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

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
  EXPECT_FALSE(has(t, "diagonal")) << t;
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
  const std::string whole = animation_alt_text(a, FigureOptions{}, m);
  EXPECT_EQ(whole.rfind("An animation of 60 frames at 30 frames per second", 0), 0u) << whole;
  EXPECT_TRUE(has(whole, "In 2 steps: 1) one; 2) two.")) << whole;
  EXPECT_TRUE(has(whole, "The last frame: A rotation by phi = 100°")) << whole;
  PanelExtras f;
  f.frame_index = 29;
  f.t = 0.5;
  f.angle_t_rad = 50 * M_PI / 180;
  f.caption = "two";
  const std::string frame = frame_alt_text(a, FigureOptions{}, m, f);
  EXPECT_EQ(frame.rfind("Frame 30 of 60 of an animation, t = 0.5: the body has turned by phi(t) = 50° of 100°", 0), 0u)
      << frame;
  EXPECT_TRUE(has(frame, "Step: two.")) << frame;
}

}  // namespace
}  // namespace rotviz::render
