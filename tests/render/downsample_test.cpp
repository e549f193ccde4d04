// SPDX-License-Identifier: MIT
// Linear-light, premultiplied box downsampling. No GL needed.
#include "rotviz/render/image/downsample.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace {

using rotviz::render::image::downsample_box_linear;
using rotviz::render::image::Image;

void set(Image& img, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b, std::uint8_t a) {
  std::uint8_t* p = img.pixel(x, y);
  p[0] = r, p[1] = g, p[2] = b, p[3] = a;
}

TEST(Downsample, HalfWhiteHalfBlackIsLinearGrey188Not128) {
  Image img(2, 2);
  set(img, 0, 0, 255, 255, 255, 255);
  set(img, 1, 0, 0, 0, 0, 255);
  set(img, 0, 1, 0, 0, 0, 255);
  set(img, 1, 1, 255, 255, 255, 255);
  const Image out = downsample_box_linear(img, 2);
  ASSERT_EQ(out.width, 1);
  ASSERT_EQ(out.height, 1);
  // linear 0.5 → sRGB 1.055·0.5^(1/2.4) − 0.055 = 0.7354 → 187.5 → 188
  EXPECT_EQ(out.pixel(0, 0)[0], 188);
  EXPECT_EQ(out.pixel(0, 0)[1], 188);
  EXPECT_EQ(out.pixel(0, 0)[2], 188);
  EXPECT_EQ(out.pixel(0, 0)[3], 255);
}

TEST(Downsample, UniformBlocksReproduceEveryLevel) {
  for (int factor : {2, 3, 4}) {
    Image img(256 * factor, factor);
    for (int x = 0; x < img.width; ++x)
      for (int y = 0; y < factor; ++y) {
        const auto v = static_cast<std::uint8_t>(x / factor);
        set(img, x, y, v, static_cast<std::uint8_t>(255 - v), v, 255);
      }
    const Image out = downsample_box_linear(img, factor);
    for (int v = 0; v < 256; ++v) {
      ASSERT_EQ(out.pixel(v, 0)[0], v) << "factor " << factor;
      ASSERT_EQ(out.pixel(v, 0)[1], 255 - v) << "factor " << factor;
      ASSERT_EQ(out.pixel(v, 0)[3], 255);
    }
  }
}

TEST(Downsample, TransparentPixelsDoNotDarkenEdges) {
  // One opaque red pixel and three transparent black ones (a shape's edge on a transparent
  // background): the colour stays red, coverage is 1/4. Straight averaging would give (64, 0, 0).
  Image img(2, 2);
  set(img, 0, 0, 255, 0, 0, 255);
  const Image out = downsample_box_linear(img, 2);
  EXPECT_EQ(out.pixel(0, 0)[0], 255);
  EXPECT_EQ(out.pixel(0, 0)[1], 0);
  EXPECT_EQ(out.pixel(0, 0)[2], 0);
  EXPECT_EQ(out.pixel(0, 0)[3], 64);  // 255 / 4 = 63.75
}

TEST(Downsample, AlphaWeightsTheColours) {
  // White at α 255 and black at α 85: linear (1·1 + 0·⅓) / (1 + ⅓) = 0.75 → sRGB 225.
  Image img(2, 1);
  set(img, 0, 0, 255, 255, 255, 255);
  set(img, 1, 0, 0, 0, 0, 85);
  const Image out = downsample_box_linear(img, 1);
  EXPECT_EQ(out, img);
  Image wide(2, 2);
  set(wide, 0, 0, 255, 255, 255, 255);
  set(wide, 1, 0, 0, 0, 0, 85);
  set(wide, 0, 1, 255, 255, 255, 255);
  set(wide, 1, 1, 0, 0, 0, 85);
  const Image o = downsample_box_linear(wide, 2);
  EXPECT_EQ(o.pixel(0, 0)[0], 225);
  EXPECT_EQ(o.pixel(0, 0)[3], 170);
}

TEST(Downsample, FullyTransparentBlockIsZero) {
  Image img(3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x) set(img, x, y, 200, 100, 50, 0);
  const Image out = downsample_box_linear(img, 3);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(out.pixel(0, 0)[c], 0);
}

TEST(Downsample, BlocksAreIndependent) {
  Image img(6, 3);  // factor 3 → 2×1: left block white, right block black
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 6; ++x) {
      const std::uint8_t v = x < 3 ? 255 : 0;
      set(img, x, y, v, v, v, 255);
    }
  const Image out = downsample_box_linear(img, 3);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.pixel(0, 0)[0], 255);
  EXPECT_EQ(out.pixel(1, 0)[0], 0);
}

TEST(Downsample, RejectsBadFactors) {
  EXPECT_THROW(downsample_box_linear(Image(4, 4), 0), std::invalid_argument);
  EXPECT_THROW(downsample_box_linear(Image(4, 6), 4), std::invalid_argument);
  EXPECT_THROW(downsample_box_linear(Image(5, 4), 2), std::invalid_argument);
}

TEST(Downsample, SrgbTransferFunctionsAreInverse) {
  for (int v = 0; v <= 255; ++v) {
    const double e = v / 255.0;
    EXPECT_NEAR(rotviz::render::image::linear_to_srgb(rotviz::render::image::srgb_to_linear(e)), e, 1e-12);
  }
  EXPECT_NEAR(rotviz::render::image::srgb_to_linear(0.5), 0.21404, 1e-5);
}

}  // namespace
