// SPDX-License-Identifier: MIT
// The joint outline of a fill's rings (rotviz/render/vector/fill_outline.hpp).
#include "rotviz/render/vector/fill_outline.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace rotviz::render::vector {
namespace {

using Ring = std::vector<glm::dvec2>;

double area(const Ring& r) {  // signed, shoelace
  double a = 0;
  for (std::size_t i = 0; i < r.size(); ++i) a += r[i].x * r[(i + 1) % r.size()].y - r[(i + 1) % r.size()].x * r[i].y;
  return 0.5 * a;
}

/// Two pieces of a square cut down its middle (a BSP cut) become the square: four corners, no
/// edge along the cut.
TEST(FillOutline, TwoPiecesOfACutSquareAreOneLoopOfFourCorners) {
  const std::vector<Ring> loops = fill_outline({{{0, 0}, {1, 0}, {1, 2}, {0, 2}}, {{1, 0}, {2, 0}, {2, 2}, {1, 2}}});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
  EXPECT_DOUBLE_EQ(area(loops[0]), 4.0);
  for (const glm::dvec2& p : loops[0]) EXPECT_NE(p.x, 1.0) << "a corner on the cut";
}

/// A piece whose neighbour's corner lies inside its edge (a T-junction) still joins: its edge
/// is split at that corner first.
TEST(FillOutline, ATJunctionJoins) {
  const std::vector<Ring> loops =
      fill_outline({{{0, 0}, {2, 0}, {2, 1}, {0, 1}}, {{0, 1}, {1, 1}, {1, 2}, {0, 2}}, {{1, 1}, {2, 1}, {2, 2}, {1, 2}}});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].size(), 4u);
  EXPECT_DOUBLE_EQ(area(loops[0]), 4.0);
}

/// Pieces around a hole keep the hole: an outer loop and an inner one the other way round,
/// which the non-zero rule leaves empty.
TEST(FillOutline, PiecesAroundAHoleKeepTheHole) {
  std::vector<Ring> frame;  // a 3 × 3 square without its middle cell, as 8 unit cells
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (x != 1 || y != 1) frame.push_back({{x, y}, {x + 1, y}, {x + 1, y + 1}, {x, y + 1}});
  const std::vector<Ring> loops = fill_outline(frame);
  ASSERT_EQ(loops.size(), 2u);
  double total = 0;
  for (const Ring& r : loops) {
    EXPECT_EQ(r.size(), 4u);
    total += area(r);
  }
  EXPECT_DOUBLE_EQ(total, 8.0);
}

/// Rings that do not touch stay as they are.
TEST(FillOutline, ApartRingsStayApart) {
  const std::vector<Ring> loops = fill_outline({{{0, 0}, {1, 0}, {0, 1}}, {{5, 5}, {6, 5}, {5, 6}}});
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_DOUBLE_EQ(area(loops[0]) + area(loops[1]), 1.0);
}

}  // namespace
}  // namespace rotviz::render::vector
