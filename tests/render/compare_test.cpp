// SPDX-License-Identifier: MIT
// Image comparison and the diff picture. No GL needed.
#include "rotviz/render/image/compare.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using rotviz::render::image::compare_images;
using rotviz::render::image::CompareResult;
using rotviz::render::image::Image;
using rotviz::render::image::make_diff_image;

Image flat(int w, int h, std::uint8_t v, std::uint8_t a = 255) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.pixel_count(); ++i) {
    img.rgba[i * 4] = img.rgba[i * 4 + 1] = img.rgba[i * 4 + 2] = v;
    img.rgba[i * 4 + 3] = a;
  }
  return img;
}

TEST(Compare, IdenticalImages) {
  const CompareResult r = compare_images(flat(10, 10, 40), flat(10, 10, 40));
  EXPECT_TRUE(r.identical);
  EXPECT_TRUE(r.within_tolerance);
  EXPECT_EQ(r.max_delta_seen, 0);
  EXPECT_EQ(r.pixels_over, 0u);
  EXPECT_EQ(r.share, 0.0);
  EXPECT_EQ(r.width, 10);
  EXPECT_EQ(r.height, 10);
}

TEST(Compare, OnePixelOverTheDelta) {
  const Image expected = flat(10, 10, 40);
  Image actual = expected;
  actual.pixel(3, 4)[1] = 43;  // green +3
  const CompareResult strict = compare_images(expected, actual, {.max_delta = 2, .max_share = 0.0});
  EXPECT_FALSE(strict.identical);
  EXPECT_FALSE(strict.within_tolerance);
  EXPECT_EQ(strict.max_delta_seen, 3);
  EXPECT_EQ(strict.pixels_over, 1u);
  EXPECT_DOUBLE_EQ(strict.share, 0.01);
  EXPECT_TRUE(compare_images(expected, actual, {.max_delta = 2, .max_share = 0.01}).within_tolerance);
  EXPECT_FALSE(compare_images(expected, actual, {.max_delta = 2, .max_share = 0.0099}).within_tolerance);
}

TEST(Compare, DifferenceWithinTheDeltaIsNotCounted) {
  const Image expected = flat(10, 10, 40);
  Image actual = expected;
  actual.pixel(0, 0)[3] = 252;  // alpha −3
  const CompareResult r = compare_images(expected, actual, {.max_delta = 3, .max_share = 0.0});
  EXPECT_FALSE(r.identical);
  EXPECT_TRUE(r.within_tolerance);
  EXPECT_EQ(r.max_delta_seen, 3);
  EXPECT_EQ(r.pixels_over, 0u);
}

TEST(Compare, ColourOfFullyTransparentPixelsIsIgnored) {
  const CompareResult r = compare_images(flat(4, 4, 0, 0), flat(4, 4, 200, 0));
  EXPECT_TRUE(r.identical);
  EXPECT_FALSE(compare_images(flat(4, 4, 0, 1), flat(4, 4, 200, 1)).identical);
}

TEST(Compare, SizeMismatchIsAnErrorNotADifference) {
  try {
    compare_images(flat(10, 10, 0), flat(10, 11, 0));
    FAIL() << "no error for different sizes";
  } catch (const rotviz::render::image::ImageSizeMismatch& e) {
    EXPECT_STREQ(e.what(), "image sizes differ: expected 10x10, actual 10x11");
  }
  EXPECT_THROW(make_diff_image(flat(3, 2, 0), flat(2, 3, 0), 0), rotviz::render::image::ImageSizeMismatch);
}

TEST(Compare, RejectsToleranceOutOfRange) {
  EXPECT_THROW(compare_images(flat(2, 2, 0), flat(2, 2, 0), {.max_delta = 256, .max_share = 0.0}), std::invalid_argument);
  EXPECT_THROW(compare_images(flat(2, 2, 0), flat(2, 2, 0), {.max_delta = 0, .max_share = 1.5}), std::invalid_argument);
}

TEST(Compare, DiffImageMarksOverPixelsOverAFadedCopy) {
  Image expected = flat(20, 20, 255);
  for (int x = 0; x < 20; ++x) expected.pixel(x, 15)[0] = expected.pixel(x, 15)[1] = expected.pixel(x, 15)[2] = 0;
  Image actual = expected;
  actual.pixel(10, 10)[2] = 0;   // over (255 levels)
  actual.pixel(2, 2)[0] = 253;   // within max_delta 2
  const Image diff = make_diff_image(expected, actual, 2);
  ASSERT_EQ(diff.width, 20);
  ASSERT_EQ(diff.height, 20);
  auto rgb = [&](int x, int y) {
    const std::uint8_t* p = diff.pixel(x, y);
    return std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(p[2]) + "," + std::to_string(p[3]);
  };
  EXPECT_EQ(rgb(10, 10), "255,0,255,255");    // the differing pixel: magenta
  EXPECT_EQ(rgb(13, 7), "255,170,255,255");   // 3 px away: halo
  EXPECT_EQ(rgb(2, 2), "255,150,0,255");      // differs within tolerance: orange
  EXPECT_EQ(rgb(18, 2), "250,250,250,255");   // unchanged white: light grey
  EXPECT_EQ(rgb(18, 15), "190,190,190,255");  // unchanged black: faded, still darker than white
  EXPECT_EQ(rgb(14, 10), "250,250,250,255");  // 4 px away: outside the halo
}

}  // namespace
