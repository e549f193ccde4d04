// SPDX-License-Identifier: MIT
// The outline of a transparent figure (rotviz/render/image/outline.hpp): a black line on a
// transparent image, outlined in white, stays visible composited over white and over a
// near-black slide; a uniform translucent face gets no outline inside.
#include <gtest/gtest.h>

#include <cmath>

#include "rotviz/render/image/outline.hpp"

namespace {

using rotviz::render::image::add_outline;
using rotviz::render::image::Image;

/// Luminance (0..1, display values are enough here) of pixel (x, y) composited over `slide`.
double over(const Image& img, int x, int y, double slide) {
  const std::uint8_t* p = img.pixel(x, y);
  const double a = p[3] / 255.0;
  return (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0 * a + slide * (1.0 - a);
}

TEST(Outline, ABlackLineStaysVisibleOnDarkAndLightSlides) {
  Image img(21, 9);
  for (int x = 2; x < 19; ++x) {  // a black, opaque line along row 4
    std::uint8_t* p = img.pixel(x, 4);
    p[0] = p[1] = p[2] = 0;
    p[3] = 255;
  }
  const Image before = img;
  add_outline(img, {1.0f, 1.0f, 1.0f}, 1.5f);
  // Without the outline the line is invisible on a near-black slide: every pixel ≤ 0.1.
  double before_max = 0.0, after_max = 0.0;
  for (int y = 0; y < 9; ++y)
    for (int x = 0; x < 21; ++x) {
      before_max = std::max(before_max, over(before, x, y, 0.05));
      after_max = std::max(after_max, over(img, x, y, 0.05));
    }
  EXPECT_LE(before_max, 0.05 + 1e-9);
  EXPECT_GE(after_max, 0.95);  // a white rim beside the line
  EXPECT_NEAR(over(img, 10, 3, 0.05), 1.0, 0.01);  // right above the line
  EXPECT_NEAR(over(img, 10, 5, 0.05), 1.0, 0.01);  // and below it
  // The line itself is unchanged, so on white it is as dark as before.
  EXPECT_EQ(img.pixel(10, 4)[3], 255);
  EXPECT_EQ(img.pixel(10, 4)[0], 0);
  EXPECT_NEAR(over(img, 10, 4, 1.0), 0.0, 1e-9);
  // Beyond the radius nothing is added.
  EXPECT_EQ(img.pixel(10, 1)[3], 0);
  EXPECT_EQ(img.pixel(10, 7)[3], 0);
}

TEST(Outline, NoRimInsideAUniformTranslucentFace) {
  Image img(12, 12);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = 200, p[1] = 180, p[2] = 150, p[3] = 115;
    }
  const Image before = img;
  add_outline(img, {1.0f, 1.0f, 1.0f}, 2.0f);
  EXPECT_EQ(img, before);
}

}  // namespace
