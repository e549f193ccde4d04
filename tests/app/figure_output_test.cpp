// SPDX-License-Identifier: MIT
// A figure as a file's bytes without naming a backend (rotviz/app/output/figure_output.hpp), as the
// explorer uses it: the vector formats need no GL context and record the scene; the request of
// an explorer view at t carries the frame's motion and panel extras.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "rotviz/app/explore/frame.hpp"
#include "rotviz/app/output/figure_output.hpp"
#include "rotviz/app/output/recorded_scene.hpp"
#include "rotviz/app/output/still.hpp"

namespace rotviz::app {
namespace {

ExploreState state(const QueryParams& params) {
  SceneLibrary lib;
  lib.scenes.push_back(default_scene());
  return parse_explore_state(params, lib);
}

TEST(FigureOutput, ExplorerViewAsPdfRecordsItsScene) {
  const ExploreState s = state({{"axis", "0,0,1"}, {"angle", "30"}, {"width", "320"}, {"height", "180"}});
  const auto pdf = explore_pdf(s);
  ASSERT_GT(pdf.size(), 5u);
  EXPECT_EQ(std::string(pdf.begin(), pdf.begin() + 5), "%PDF-");
  const RecordedScene r = read_recorded_scene(pdf, "view.pdf");
  EXPECT_EQ(r.format, "PDF");
  EXPECT_EQ(r.scene, explore_scene_toml(s));
}

TEST(FigureOutput, SvgAndEpsTooButPngIsNoVectorFormat) {
  const FigureRequest r = explore_figure(state({{"axis", "1,0,0"}, {"angle", "40"}, {"width", "200"}, {"height", "120"}}));
  const auto svg = vector_figure_bytes(r, OutputFormat::svg);
  const std::string text(svg.begin(), svg.end());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  const auto eps = vector_figure_bytes(r, OutputFormat::eps);
  EXPECT_EQ(std::string(eps.begin(), eps.begin() + 4), "%!PS");
  EXPECT_THROW(vector_figure_bytes(r, OutputFormat::png), std::invalid_argument);
}

// The explorer's alt text (its X-Alt-Text header) is the one `rotviz render --alt-text` prints.
TEST(FigureOutput, ExplorerAltTextIsRendersOwn) {
  const ExploreState s = state({{"axis", "0,0,1"}, {"angle", "30"}, {"no-overlay", "1"}});
  EXPECT_EQ(explore_alt_text(s), still_alt_text(s.scene));
  EXPECT_NE(explore_alt_text(s), explore_alt_text(state({{"axis", "0,0,1"}, {"angle", "31"}, {"no-overlay", "1"}})));
  const std::string frame = explore_alt_text(state({{"axis", "0,0,1"}, {"angle", "30"}, {"t", "0.5"}}));
  EXPECT_NE(frame, explore_alt_text(state({{"axis", "0,0,1"}, {"angle", "30"}})));  // a frame says where on the path
  const auto svg = explore_svg(s);
  EXPECT_EQ(read_recorded_scene(svg, "view.svg").scene, explore_scene_toml(s));
}

TEST(FigureOutput, AViewAtTIsAFrameOfThePath) {
  const FigureRequest still = explore_figure(state({{"axis", "0,0,1"}, {"angle", "60"}}));
  EXPECT_FALSE(still.input.motion.has_value());
  EXPECT_FALSE(still.extras.animated());
  const FigureRequest frame = explore_figure(state({{"axis", "0,0,1"}, {"angle", "60"}, {"t", "0.5"}}));
  ASSERT_TRUE(frame.input.motion.has_value());
  EXPECT_NEAR(frame.input.motion->angle_rad, 30.0 * 3.14159265358979 / 180.0, 1e-6);  // geodesic: φ(t) = t φ
  ASSERT_TRUE(frame.extras.t.has_value());
  EXPECT_DOUBLE_EQ(*frame.extras.t, 0.5);
  EXPECT_EQ(frame.extras.path_name, "geodesic");
}

}  // namespace
}  // namespace rotviz::app
