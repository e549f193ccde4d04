// SPDX-License-Identifier: MIT
// AnimationPlan and FrameSelection (rotviz/app/scene/animation.hpp): the time line of an animation — easing,
// motion stages, fades, the compared path, the orbit — and the shares of --shard.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "rotviz/app/scene/animation.hpp"
#include "rotviz/core/axis_angle.hpp"

namespace rotviz::app {
namespace {

const Eigen::Matrix3d kA = core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 2.0);

float opacity_of(const FramePose& f, bool render::figure::FigureElements::*e) {
  for (const auto& fade : f.fades)
    if (fade.element == e) return fade.opacity;
  return 1.0f;
}

TEST(Easing, EndsAreExactAndItIsIncreasing) {
  for (const Easing e : {Easing::linear, Easing::ease_in_out}) {
    EXPECT_EQ(ease(e, 0.0), 0.0);
    EXPECT_EQ(ease(e, 1.0), 1.0);
    double last = 0;
    for (int i = 1; i <= 100; ++i) {
      const double v = ease(e, i / 100.0);
      EXPECT_GT(v, last);
      last = v;
    }
  }
  EXPECT_NEAR(ease(Easing::ease_in_out, 0.25), 0.5 * (1 - std::cos(std::numbers::pi / 4)), 1e-15);
}

TEST(AnimationPlan, MotionStagesShareTheTurnAndStillStagesHoldIt) {
  AnimationSettings s;
  s.fps = 10;
  s.fade_s = 0;
  s.stages = {{"first", 1.0, {}, true}, {"hold", 1.0, {}, false}, {"second", 1.0, {}, true}};
  s.frames = 31;  // 3 s × 10 frames/s + the last frame at u = 1
  const AnimationPlan plan(kA, s, 0);
  EXPECT_NEAR(plan.at(0).t, 0.0, 1e-15);
  EXPECT_NEAR(plan.at(5).t, 0.25, 1e-12);   // half of the first motion stage
  EXPECT_NEAR(plan.at(10).t, 0.5, 1e-12);   // the end of the first
  EXPECT_NEAR(plan.at(15).t, 0.5, 1e-12);   // held
  EXPECT_NEAR(plan.at(20).t, 0.5, 1e-12);
  EXPECT_NEAR(plan.at(25).t, 0.75, 1e-12);
  EXPECT_NEAR(plan.at(30).t, 1.0, 1e-15);
  EXPECT_EQ(plan.at(5).stage, 0);
  EXPECT_EQ(plan.at(15).stage, 1);
  EXPECT_EQ(plan.at(30).stage, 2);
  EXPECT_TRUE(plan.at(30).pose.isApprox(kA, 1e-12));
  const auto starts = plan.stage_starts();
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_NEAR(starts[1], 1.0 / 3, 1e-15);
  EXPECT_NEAR(starts[2], 2.0 / 3, 1e-15);
}

TEST(AnimationPlan, AStagesElementsAreAbsentBeforeItFadeInAndStay) {
  AnimationSettings s;
  s.fps = 10;
  s.fade_s = 0.4;
  s.stages = {{"", 1.0, {&render::figure::FigureElements::v0}, true}, {"", 1.0, {&render::figure::FigureElements::rhombus}, false}};
  s.frames = 21;
  const AnimationPlan plan(kA, s, 0);
  const auto v0 = &render::figure::FigureElements::v0, rhombus = &render::figure::FigureElements::rhombus,
             axis = &render::figure::FigureElements::axis;
  EXPECT_EQ(opacity_of(plan.at(0), v0), 0.0f);
  EXPECT_EQ(opacity_of(plan.at(0), rhombus), 0.0f);
  EXPECT_EQ(opacity_of(plan.at(0), axis), 1.0f);  // in no stage: there from the start
  // Halfway through the fade: smoothstep(0.5) = 0.5.
  EXPECT_NEAR(opacity_of(plan.at(2), v0), 0.5f, 1e-6);
  EXPECT_EQ(opacity_of(plan.at(4), v0), 1.0f);
  EXPECT_EQ(opacity_of(plan.at(9), rhombus), 0.0f);
  EXPECT_GT(opacity_of(plan.at(11), rhombus), 0.0f);
  EXPECT_LT(opacity_of(plan.at(11), rhombus), 1.0f);
  EXPECT_TRUE(plan.at(14).fades.empty());
  EXPECT_TRUE(plan.at(20).fades.empty());
}

TEST(AnimationPlan, TheComparedPathTurnsAboutTheSameAxisAtItsOwnRate) {
  AnimationSettings s;
  s.frames = 11;
  s.compare = true;
  const AnimationPlan plan(kA, s, 0);
  for (int k = 0; k < 11; ++k) {
    const FramePose f = plan.at(k);
    ASSERT_TRUE(f.compare_pose);
    EXPECT_NEAR(f.angle_rad, f.t * 2.0, 1e-12);                                 // geodesic: tφ
    EXPECT_NEAR(std::tan(f.compare_angle_rad / 2), f.t * std::tan(1.0), 1e-12);  // Cayley: tan(φ(t)/2) = t tan(φ/2)
    const Eigen::Vector3d w = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
    EXPECT_TRUE((*f.compare_pose * w).isApprox(w, 1e-12));
  }
  EXPECT_TRUE(plan.at(10).compare_pose->isApprox(kA, 1e-12));
}

TEST(AnimationPlan, TheOrbitTurnsTheAzimuthLinearlyInTime) {
  AnimationSettings s;
  s.frames = 5;
  s.orbit_deg = 80;
  s.easing = Easing::ease_in_out;  // the motion eases; the camera does not
  const AnimationPlan plan(kA, s, -30);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(plan.at(k).azimuth_deg, -30 + 20.0 * k, 1e-12);
}

TEST(FrameSelection, EveryLayoutSplitsTheRangeIntoDisjointSharesThatCoverIt) {
  for (const bool contiguous : {false, true})
    for (int n : {1, 2, 7, 60})
      for (int shards : {1, 2, 3, 8, 61}) {
        std::multiset<int> seen;
        for (int k = 0; k < shards; ++k) {
          FrameSelection s;
          s.first = n > 2 ? 1 : 0;
          s.end = n;
          s.shard_index = k;
          s.shard_count = shards;
          s.contiguous = contiguous;
          const auto frames = s.frames();
          for (std::size_t i = 1; contiguous && i < frames.size(); ++i) EXPECT_EQ(frames[i], frames[i - 1] + 1);
          seen.insert(frames.begin(), frames.end());
        }
        const int first = n > 2 ? 1 : 0;
        ASSERT_EQ(static_cast<int>(seen.size()), n - first) << contiguous << " " << n << " " << shards;
        for (int f = first; f < n; ++f) EXPECT_EQ(seen.count(f), 1u);
      }
}

}  // namespace
}  // namespace rotviz::app
