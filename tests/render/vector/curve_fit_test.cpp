// SPDX-License-Identifier: MIT
// Smooth runs of a polyline as cubic Bézier curves (rotviz/render/vector/curve_fit.hpp).
#include "rotviz/render/vector/curve_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rotviz::render::vector {
namespace {

glm::dvec2 at(const glm::dvec2& a, const PathStep& s, double u) {
  const double v = 1.0 - u;
  return v * v * v * a + 3.0 * v * v * u * s.c1 + 3.0 * v * u * u * s.c2 + u * u * u * s.to;
}

/// D's rim: a circle of 128 corners, radius 100 px, becomes a few curves that stay within the
/// tolerance of the circle everywhere.
TEST(CurveFit, ACircleOf128CornersIsAFewCurvesWithinTheTolerance) {
  std::vector<glm::dvec2> ring;
  for (int k = 0; k < 128; ++k) ring.emplace_back(100.0 * std::cos(2 * M_PI * k / 128), 100.0 * std::sin(2 * M_PI * k / 128));
  const CurvePath p = fit_curves(ring, true, 0.1);
  ASSERT_FALSE(p.steps.empty());
  EXPECT_LE(p.steps.size(), 16u);
  glm::dvec2 from = p.start;
  for (const PathStep& s : p.steps) {
    ASSERT_TRUE(s.curve);
    for (int k = 0; k <= 20; ++k) EXPECT_NEAR(glm::length(at(from, s, k / 20.0)), 100.0, 0.1 + 0.3);  // the polygon is 0.3 px inside
    from = s.to;
  }
  EXPECT_EQ(from, p.start) << "closed";
}

/// Corners stay corners: a square is four straight steps.
TEST(CurveFit, ASquareStaysFourLines) {
  const CurvePath p = fit_curves({{0, 0}, {10, 0}, {10, 10}, {0, 10}}, true, 0.1);
  ASSERT_EQ(p.steps.size(), 4u);
  for (const PathStep& s : p.steps) EXPECT_FALSE(s.curve);
}

/// An arc ending in a long straight cut (a piece of D) keeps the cut straight and its corners.
TEST(CurveFit, AStraightCutAfterAnArcStaysStraight) {
  std::vector<glm::dvec2> open;
  for (int k = 0; k <= 32; ++k) open.emplace_back(50.0 * std::cos(M_PI * k / 64), 50.0 * std::sin(M_PI * k / 64));
  open.emplace_back(0.0, -40.0);
  const CurvePath p = fit_curves(open, false, 0.1);
  ASSERT_GE(p.steps.size(), 2u);
  EXPECT_TRUE(p.steps.front().curve);
  EXPECT_FALSE(p.steps.back().curve);
  EXPECT_EQ(p.steps.back().to, glm::dvec2(0.0, -40.0));
  EXPECT_LT(p.steps.size(), 8u);
}

}  // namespace
}  // namespace rotviz::render::vector
