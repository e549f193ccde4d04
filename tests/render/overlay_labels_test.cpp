// SPDX-License-Identifier: MIT
/// Label placement (rotviz/render/figure/labels.hpp), pure CPU: crowded anchors, picture edges, the panel.

#include <gtest/gtest.h>

#include <random>

#include "rotviz/render/figure/labels.hpp"

namespace rotviz::render {
namespace {

figure::LabelLayout layout_640x360() {
  figure::LabelLayout l;
  l.bounds = figure::Rect{{4, 4}, {636, 356}};
  l.gap_px = 4;
  l.spacing_px = 2;
  return l;
}

::testing::AssertionResult no_two_overlap(const std::vector<figure::LabelPlacement>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t k = i + 1; k < p.size(); ++k)
      if (p[i].box.overlaps(p[k].box))
        return ::testing::AssertionFailure() << "labels " << i << " and " << k << " overlap";
  return ::testing::AssertionSuccess();
}

TEST(LabelPlacement, ALoneLabelGoesAlongItsDirection) {
  const figure::LabelRequest r{{320, 180}, {1, 0}, {20, 14}, 0};
  const auto p = figure::place_labels(std::span(&r, 1), {}, layout_640x360());
  ASSERT_EQ(p.size(), 1u);
  EXPECT_TRUE(p[0].clear);
  EXPECT_FLOAT_EQ(p[0].box.min.x, 324.0f);  // anchor + gap
  EXPECT_FLOAT_EQ(p[0].box.min.y, 173.0f);  // centred on the anchor's row
}

/// Every kept label's leader (if any) is at most kMaxLeaderHeights × its height.
::testing::AssertionResult short_leaders(const std::vector<figure::LabelRequest>& rs, const std::vector<figure::LabelPlacement>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i].leader && glm::length((*p[i].leader)[1] - (*p[i].leader)[0]) > figure::kMaxLeaderHeights * rs[i].size.y + 1e-3f)
      return ::testing::AssertionFailure() << "label " << i << "'s leader is too long";
  return ::testing::AssertionSuccess();
}

TEST(LabelPlacement, CrowdedAnchorsGetSeparateBoxesInsideThePicture) {
  // Fifteen labels (as many as a figure has) anchored within a few pixels of one point: those
  // that find a place within a leader's reach keep apart, inside the picture; the others are
  // dropped, the less important ones (placed last) first.
  std::vector<figure::LabelRequest> rs;
  for (int i = 0; i < 15; ++i)
    rs.push_back({{300.0f + static_cast<float>(i % 3), 170.0f + static_cast<float>(i % 5)},
                  {i % 2 ? 1.0f : -1.0f, 0.0f},
                  {18.0f + static_cast<float>(i % 4) * 6.0f, 16.0f},
                  i});
  const auto p = figure::place_labels(rs, {}, layout_640x360());
  EXPECT_TRUE(no_two_overlap(p));
  EXPECT_TRUE(short_leaders(rs, p));
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].dropped) {
      EXPECT_STREQ(p[i].reason, "no_room") << i;
      EXPECT_TRUE(p[i].box.empty()) << i;
      continue;
    }
    ++kept;
    EXPECT_TRUE(p[i].clear) << i;
    EXPECT_TRUE(layout_640x360().bounds.contains(p[i].box)) << i;
  }
  EXPECT_GE(kept, 6u);  // about six fit around one point within a leader's reach
  for (std::size_t i = 0; i < 5; ++i) EXPECT_FALSE(p[i].dropped) << i << ": an important label gave way";
}

TEST(LabelPlacement, AnchorsOffThePictureAreClampedInsideOrDropped) {
  // A box clamped inside the picture far from its anchor would need a leader longer than the
  // limit: such a label is dropped; one whose anchor is at the edge stays, inside.
  const std::vector<figure::LabelRequest> rs = {{{-50, -50}, {-1, -1}, {30, 16}, 0},
                                        {{700, 400}, {1, 1}, {30, 16}, 1},
                                        {{639, 10}, {1, 0}, {30, 16}, 2},
                                        {{5, 359}, {0, 1}, {30, 16}, 3}};
  const auto p = figure::place_labels(rs, {}, layout_640x360());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!p[i].dropped) EXPECT_TRUE(layout_640x360().bounds.contains(p[i].box)) << i;
  EXPECT_TRUE(p[0].dropped);
  EXPECT_TRUE(p[1].dropped);
  EXPECT_FALSE(p[2].dropped);
  EXPECT_FALSE(p[3].dropped);
  EXPECT_TRUE(no_two_overlap(p));
  EXPECT_TRUE(short_leaders(rs, p));
}

TEST(LabelPlacement, LabelsAvoidThePanel) {
  const figure::Rect panel{{0, 0}, {250, 200}};
  std::vector<figure::LabelRequest> rs;
  for (int i = 0; i < 6; ++i) rs.push_back({{240, 100 + 10.0f * static_cast<float>(i)}, {-1, 0}, {24, 16}, i});
  const auto p = figure::place_labels(rs, std::span(&panel, 1), layout_640x360());
  std::size_t kept = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i].dropped) continue;
    ++kept;
    EXPECT_TRUE(p[i].clear) << i;
    EXPECT_FALSE(p[i].box.overlaps(panel)) << i;
  }
  EXPECT_GE(kept, 4u);
  EXPECT_FALSE(p[0].dropped);
  EXPECT_TRUE(no_two_overlap(p));
  EXPECT_TRUE(short_leaders(rs, p));
}

TEST(LabelPlacement, SeededRandomScenesNeverOverlapWhenThereIsRoom) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> x(0, 640), y(0, 360), d(-1, 1);
  for (int scene = 0; scene < 50; ++scene) {
    std::vector<figure::LabelRequest> rs;
    for (int i = 0; i < 15; ++i) rs.push_back({{x(rng), y(rng)}, {d(rng), d(rng)}, {28, 18}, i % 4});
    const auto p = figure::place_labels(rs, {}, layout_640x360());
    EXPECT_TRUE(no_two_overlap(p)) << "scene " << scene;
    EXPECT_TRUE(short_leaders(rs, p)) << "scene " << scene;
    for (const auto& l : p) EXPECT_TRUE(layout_640x360().bounds.contains(l.box));
  }
}

TEST(LabelPlacement, WithNoRoomLeftTheLessImportantLabelIsDroppedAndSaysWhy) {
  figure::LabelLayout tiny;
  tiny.bounds = figure::Rect{{0, 0}, {40, 20}};
  const std::vector<figure::LabelRequest> rs = {{{20, 10}, {}, {30, 16}, 0}, {{20, 10}, {}, {30, 16}, 1}};
  const auto p = figure::place_labels(rs, {}, tiny);
  EXPECT_TRUE(p[0].clear);
  EXPECT_TRUE(tiny.bounds.contains(p[0].box));
  EXPECT_TRUE(p[1].dropped);
  EXPECT_STREQ(p[1].reason, "no_room");
}

}  // namespace
}  // namespace rotviz::render

namespace rotviz::render {
namespace {

// Issue 22: a label keeps clear of another element's arrowhead (kHeadClearanceHeights) while
// it can — the reference's v₁ at its tip, where d⁻'s head ends, sat just above that head.
TEST(LabelPlacement, NoLabelOnAnotherElementsArrowhead) {
  // Element 2's arrow from (200, 200) to the anchor (300, 200), its head the last 16 px, 3 px
  // in radius; the label (element 1) prefers the spot just above the head, which crosses no line.
  figure::LabelRequest r;
  r.anchor = {300, 200};
  r.away = {-0.3f, -1};
  r.size = {24, 16};
  r.owner = 1;
  figure::ScreenSegment head{{284, 200}, {300, 200}, 3.0f, 2};
  head.head = true;
  const figure::ScreenSegment lines[] = {{{200, 200}, {284, 200}, 1.5f, 2, true}, head};
  const figure::LabelLayout layout{figure::Rect{{0, 0}, {640, 360}}, 4.0f, 2.0f};
  const auto p = figure::place_labels(std::span(&r, 1), {}, lines, layout);
  ASSERT_FALSE(p[0].dropped);
  const figure::Rect near_head = figure::Rect{{284, 200}, {300, 200}}.expanded(3.0f + figure::kHeadClearanceHeights * r.size.y - 0.01f);
  EXPECT_FALSE(p[0].box.overlaps(near_head)) << p[0].box.min.x << " " << p[0].box.min.y;
  // Without the head flag the same segment is only a line: the label takes the spot above it.
  figure::ScreenSegment line = head;
  line.head = false;
  const figure::ScreenSegment plain[] = {lines[0], line};
  EXPECT_TRUE(figure::place_labels(std::span(&r, 1), {}, plain, layout)[0].box.overlaps(near_head));
  // The head of the label's own element does not push it away.
  figure::LabelRequest own = r;
  own.owner = 2;
  EXPECT_TRUE(figure::place_labels(std::span(&own, 1), {}, lines, layout)[0].box.overlaps(near_head));
}

TEST(LabelPlacement, LeadersCrossNoOtherElementAndNeverRunAlongAnArrow) {
  // An arrow from (100, 200) to (300, 200) of element 1, its label at the tip; a line of another
  // element (2) stands across the spot past the tip, and other lines hem the label in.
  figure::LabelRequest r;
  r.anchor = {300, 200};
  r.away = {1, 0};
  r.size = {24, 16};
  r.owner = 1;
  r.along = glm::vec2(100, 200);
  const figure::ScreenSegment lines[] = {{{100, 200}, {300, 200}, 1.5f, 1, true}, {{310, 150}, {310, 250}, 1.5f, 2}};
  const figure::LabelLayout layout{figure::Rect{{0, 0}, {640, 360}}, 4.0f, 2.0f};
  const auto p = figure::place_labels(std::span(&r, 1), {}, lines, layout);
  ASSERT_FALSE(p[0].dropped);
  EXPECT_TRUE(p[0].clear);
  if (p[0].leader) {
    const glm::vec2 d = glm::normalize((*p[0].leader)[1] - (*p[0].leader)[0]);
    EXPECT_LT(std::abs(d.y), 0.94f) << "a leader continuing the arrow";
    EXPECT_FALSE((*p[0].leader)[0].x < 310 && (*p[0].leader)[1].x > 310) << "a leader across the other element's line";
  }
  // The previous frame's place is kept while it is free…
  figure::LabelRequest again = r;
  again.previous = glm::vec2(-20, -20);
  const auto kept = figure::place_labels(std::span(&again, 1), {}, lines, layout);
  EXPECT_EQ(0.5f * (kept[0].box.min + kept[0].box.max), glm::vec2(280, 180));
  // … and when a label placed before it takes part of it, the label moves max_step_px towards
  // its new place, not at once.
  const figure::Rect taken{{262, 170}, {270, 190}};
  const auto moved = figure::place_labels(std::span(&again, 1), std::span(&taken, 1), lines, layout);
  ASSERT_FALSE(moved[0].dropped);
  const glm::vec2 c = 0.5f * (moved[0].box.min + moved[0].box.max);
  EXPECT_FALSE(moved[0].box.overlaps(taken));
  EXPECT_LE(glm::length(c - glm::vec2(280, 180)), layout.max_step_px + 0.01f) << c.x << " " << c.y;
  const auto fresh = figure::place_labels(std::span(&r, 1), std::span(&taken, 1), lines, layout);  // without a previous place
  EXPECT_GT(glm::length(0.5f * (fresh[0].box.min + fresh[0].box.max) - c), layout.max_step_px);
}

}  // namespace
}  // namespace rotviz::render
