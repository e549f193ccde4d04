// SPDX-License-Identifier: MIT
/// Label placement (rotviz/render/figure/labels.hpp), pure CPU: crowded anchors, picture edges, the panel.

#include <gtest/gtest.h>

#include <random>

#include "rotviz/render/figure/labels.hpp"

namespace rotviz::render {
namespace {

LabelLayout layout_640x360() {
  LabelLayout l;
  l.bounds = Rect{{4, 4}, {636, 356}};
  l.gap_px = 4;
  l.spacing_px = 2;
  return l;
}

::testing::AssertionResult no_two_overlap(const std::vector<LabelPlacement>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = i + 1; k < p.size(); ++k)
      if (p[i].box.overlaps(p[k].box))
        return ::testing::AssertionFailure() << "labels " << i << " and " << k << " overlap";
  return ::testing::AssertionSuccess();
}

TEST(LabelPlacement, ALoneLabelGoesAlongItsDirection) {
  const LabelRequest r{{320, 180}, {1, 0}, {20, 14}, 0};
  const auto p = place_labels(std::span(&r, 1), {}, layout_640x360());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].clear);
  EXPECT_FLOAT_EQ(p[0].box.min.x, 324.0f);  // anchor + gap
  EXPECT_FLOAT_EQ(p[0].box.min.y, 173.0f);  // centred on the anchor's row
}

TEST(LabelPlacement, CrowdedAnchorsGetSeparateBoxesInsideThePicture) {
  // Fifteen labels (as many as a figure has) anchored within a few pixels of one point.
  std::vector<LabelRequest> rs;
  for (int i = 0; i < 15; ++i)
    rs.push_back({{300.0f + static_cast<float>(i % 3), 170.0f + static_cast<float>(i % 5)},
                  {i % 2 ? 1.0f : -1.0f, 0.0f},
                  {18.0f + static_cast<float>(i % 4) * 6.0f, 16.0f},
                  i});
  const auto p = place_labels(rs, {}, layout_640x360());
  EXPECT_TRUE(no_two_overlap(p));
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(p[i].clear) << i;
    EXPECT_TRUE(layout_640x360().bounds.contains(p[i].box)) << i;
  }
}

TEST(LabelPlacement, AnchorsOffThePictureAreClampedInside) {
  const std::vector<LabelRequest> rs = {{{-50, -50}, {-1, -1}, {30, 16}, 0},
                                        {{700, 400}, {1, 1}, {30, 16}, 1},
                                        {{639, 10}, {1, 0}, {30, 16}, 2},
                                        {{5, 359}, {0, 1}, {30, 16}, 3}};
  const auto p = place_labels(rs, {}, layout_640x360());
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_TRUE(layout_640x360().bounds.contains(p[i].box)) << i;
  EXPECT_TRUE(no_two_overlap(p));
}

TEST(LabelPlacement, LabelsAvoidThePanel) {
  const Rect panel{{0, 0}, {250, 200}};
  std::vector<LabelRequest> rs;
  for (int i = 0; i < 6; ++i) rs.push_back({{240, 100 + 10.0f * static_cast<float>(i)}, {-1, 0}, {24, 16}, i});
  const auto p = place_labels(rs, std::span(&panel, 1), layout_640x360());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_TRUE(p[i].clear) << i;
    EXPECT_FALSE(p[i].box.overlaps(panel)) << i;
  }
  EXPECT_TRUE(no_two_overlap(p));
}

TEST(LabelPlacement, SeededRandomScenesNeverOverlapWhenThereIsRoom) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> x(0, 640), y(0, 360), d(-1, 1);
  for (int scene = 0; scene < 50; ++scene) {
    std::vector<LabelRequest> rs;
    for (int i = 0; i < 15; ++i) rs.push_back({{x(rng), y(rng)}, {d(rng), d(rng)}, {28, 18}, i % 4});
    const auto p = place_labels(rs, {}, layout_640x360());
    EXPECT_TRUE(no_two_overlap(p)) << "scene " << scene;
    for (const auto& l : p) EXPECT_TRUE(layout_640x360().bounds.contains(l.box));
  }
}

TEST(LabelPlacement, WithNoRoomLeftItSaysSoAndStillClamps) {
  LabelLayout tiny;
  tiny.bounds = Rect{{0, 0}, {40, 20}};
  const std::vector<LabelRequest> rs = {{{20, 10}, {}, {30, 16}, 0}, {{20, 10}, {}, {30, 16}, 1}};
  const auto p = place_labels(rs, {}, tiny);
  EXPECT_TRUE(p[0].clear);
  EXPECT_FALSE(p[1].clear);
  EXPECT_TRUE(tiny.bounds.contains(p[1].box));
}

}  // namespace
}  // namespace rotviz::render
