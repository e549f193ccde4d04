// SPDX-License-Identifier: MIT
// rotviz::render::draw and draw_vector (rotviz/render/draw.hpp), the library's one figure call:
// the figure comes with its labels and its panel (Renderer::render alone draws neither), in
// pixels and as PDF / SVG / EPS bytes; a non-rotation is refused; threads take turns.
#include "rotviz/render/draw.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "rotviz/core/axis_angle.hpp"

namespace {

using rotviz::render::figure::FigureOptions;
using rotviz::render::image::Image;
using rotviz::render::vector::VectorFormat;

rotviz::core::RotationAnalysis quarter_turn() {
  const Eigen::Matrix3d a = rotviz::core::rotation_from_axis_angle(Eigen::Vector3d(1, 1, 1).normalized(), std::numbers::pi / 2);
  return rotviz::core::analyze(a, Eigen::Vector3d(1.0, 0.2, 0.0));
}

FigureOptions options(bool panel, bool labels) {
  FigureOptions o;
  o.output.width = 960;  // the panel fits (at 480 × 270 it is left out)
  o.output.height = 540;
  o.overlay.enabled = panel;
  o.show.labels = labels;
  return o;
}

std::size_t differing_pixels(const Image& a, const Image& b) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c)
      if (a.rgba[4 * i + c] != b.rgba[4 * i + c]) {
        ++n;
        break;
      }
  return n;
}

TEST(Draw, TheFigureComesWithItsLabelsAndPanel) {
  const auto analysis = quarter_turn();
  const Image bare = rotviz::render::draw(analysis, options(false, false));
  const Image labelled = rotviz::render::draw(analysis, options(false, true));
  const Image full = rotviz::render::draw(analysis, options(true, true));
  ASSERT_EQ(full.width, 960);
  ASSERT_EQ(full.height, 540);
  ASSERT_EQ(bare.pixel_count(), full.pixel_count());
  // The labels are drawn (hundreds of pixels of glyphs and halos), and the panel on top of them.
  EXPECT_GT(differing_pixels(bare, labelled), 500u);
  EXPECT_GT(differing_pixels(labelled, full), 5000u);
  // The same call draws the same pixels again (one context, reused).
  EXPECT_EQ(differing_pixels(full, rotviz::render::draw(analysis, options(true, true))), 0u);
}

TEST(Draw, ThreadsTakeTurnsAndGetTheSamePixels) {
  const auto analysis = quarter_turn();
  FigureOptions small = options(false, true);
  small.output.width = 320;
  small.output.height = 180;
  const Image expected = rotviz::render::draw(analysis, small);
  Image a, b;
  std::thread t1([&] { a = rotviz::render::draw(analysis, small); });
  std::thread t2([&] { b = rotviz::render::draw(analysis, small); });
  t1.join();
  t2.join();
  EXPECT_EQ(differing_pixels(expected, a), 0u);
  EXPECT_EQ(differing_pixels(expected, b), 0u);
}

TEST(Draw, VectorBytesCarryTheLabelsPanelAndInfo) {
  const auto analysis = quarter_turn();
  rotviz::render::vector::DocumentInfo info;
  info.title = "quarter";
  info.description = "a quarter turn";
  const auto svg_bytes = rotviz::render::draw_vector(analysis, options(true, true), VectorFormat::svg, info);
  const std::string svg(svg_bytes.begin(), svg_bytes.end());
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("a quarter turn"), std::string::npos);  // the alt text: the SVG's <desc>
  const auto bare_bytes = rotviz::render::draw_vector(analysis, options(false, false), VectorFormat::svg);
  EXPECT_GT(svg_bytes.size(), bare_bytes.size() + 2000);  // labels and panel add glyph outlines and text
  const auto pdf = rotviz::render::draw_vector(analysis, options(true, true), VectorFormat::pdf);
  ASSERT_GT(pdf.size(), 1000u);
  EXPECT_EQ(std::string(pdf.begin(), pdf.begin() + 5), "%PDF-");
  const auto eps = rotviz::render::draw_vector(analysis, options(true, true), VectorFormat::eps);
  ASSERT_GT(eps.size(), 1000u);
  EXPECT_EQ(std::string(eps.begin(), eps.begin() + 4), "%!PS");
}

TEST(Draw, RefusesANonRotation) {
  const auto reflection = rotviz::core::analyze(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix());
  EXPECT_THROW(rotviz::render::draw(reflection, options(true, true)), std::invalid_argument);
  EXPECT_THROW(rotviz::render::draw_vector(reflection, options(true, true), VectorFormat::svg), std::invalid_argument);
}

}  // namespace
