// SPDX-License-Identifier: MIT
// [animation] euler_steps (issue 12): the plan's poses against explicit products of the
// elementary turns — R₁ after the first motion stage, R₂R₁ after the second, A after the third,
// then from I the single turn about ω, ending at A again — for intrinsic and extrinsic orders,
// and the shipped scene assets/scenes/euler_steps.toml.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <numbers>
#include <string>

#include "rotviz/app/scene/animation.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/euler.hpp"

namespace rotviz::app {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Eigen::Matrix3d rx(double deg) { return core::elementary_rotation(0, deg * kDeg); }
Eigen::Matrix3d ry(double deg) { return core::elementary_rotation(1, deg * kDeg); }
Eigen::Matrix3d rz(double deg) { return core::elementary_rotation(2, deg * kDeg); }

/// Four motion stages of 1 s each and 41 frames: frames 10, 20, 30 fall exactly on the boundaries.
AnimationSettings four_steps(const std::string& order) {
  AnimationSettings s;
  s.frames = 41;
  s.easing = Easing::ease_in_out;
  for (int i = 0; i < 4; ++i) s.stages.push_back({"step " + std::to_string(i), 1.0, {}, true});
  const auto turns = core::euler_turns_in_order(*core::parse_euler_order(order).order, {60 * kDeg, 30 * kDeg, 20 * kDeg});
  s.euler_steps.assign(turns.begin(), turns.end());
  return s;
}

void expect_matrix_near(const Eigen::Matrix3d& got, const Eigen::Matrix3d& want, const char* what) {
  EXPECT_LT((got - want).norm(), 1e-12) << what << "\ngot\n" << got << "\nwant\n" << want;
}

TEST(EulerSteps, IntrinsicZyxPlaysRxThenRyThenRzThenTheSingleTurn) {
  // ZYX intrinsic: A = R_z(60) R_y(30) R_x(20); acting on a vector, R_x comes first.
  const Eigen::Matrix3d a = rz(60) * ry(30) * rx(20);
  const AnimationPlan plan(a, four_steps("ZYX"), 0.0);
  expect_matrix_near(plan.at(0).pose, Eigen::Matrix3d::Identity(), "start");
  expect_matrix_near(plan.at(10).pose, rx(20), "after turn 1");
  expect_matrix_near(plan.at(20).pose, ry(30) * rx(20), "after turn 2");
  expect_matrix_near(plan.at(30).pose, a, "after turn 3");
  expect_matrix_near(plan.at(40).pose, a, "after the single turn");
  // Mid-way through turn 2: R_y(ease(½)·30°) composed onto R_x(20°); the angle is the pose's own.
  const FramePose mid = plan.at(15);
  const double t = ease(Easing::ease_in_out, 0.5);
  EXPECT_DOUBLE_EQ(mid.t, t);
  expect_matrix_near(mid.pose, ry(30 * t) * rx(20), "mid turn 2");
  EXPECT_NEAR(mid.angle_rad, std::acos((mid.pose.trace() - 1) / 2), 1e-12);
  // The fourth stage starts again near I and turns about ω, the axis of A: the pose's axis is
  // A's axis, at angle t·φ.
  const FramePose single = plan.at(35);
  const Eigen::AngleAxisd of_a(a), of_pose(single.pose);
  EXPECT_LT((of_pose.axis() - of_a.axis()).norm(), 1e-9);
  EXPECT_NEAR(of_pose.angle(), single.t * of_a.angle(), 1e-12);
  EXPECT_NEAR(single.angle_rad, single.t * of_a.angle(), 1e-12);
}

TEST(EulerSteps, ExtrinsicZyxPlaysRzThenRyThenRx) {
  // zyx extrinsic: A = R_x(20) R_y(30) R_z(60); R_z acts first.
  const Eigen::Matrix3d a = rx(20) * ry(30) * rz(60);
  const AnimationPlan plan(a, four_steps("zyx"), 0.0);
  expect_matrix_near(plan.at(10).pose, rz(60), "after turn 1");
  expect_matrix_near(plan.at(20).pose, ry(30) * rz(60), "after turn 2");
  expect_matrix_near(plan.at(30).pose, a, "after turn 3");
  expect_matrix_near(plan.at(40).pose, a, "at the end");
}

TEST(EulerSteps, TheShippedSceneHasItsTurnsAndEndsAtA) {
  const Scene scene = load_scene(std::string(ROTVIZ_SCENES_DIR) + "/euler_steps.toml");
  const auto& steps = scene.animation.euler_steps;
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].axis, 0);
  EXPECT_EQ(steps[1].axis, 1);
  EXPECT_EQ(steps[2].axis, 2);
  EXPECT_NEAR(steps[0].angle_rad, 20 * kDeg, 1e-15);
  expect_matrix_near(scene.rotation, rz(60) * ry(30) * rx(20), "the scene's A");
  const AnimationPlan plan(scene.rotation, scene.animation, 0.0);
  expect_matrix_near(plan.at(plan.frame_count() - 1).pose, scene.rotation, "last frame");
}

TEST(EulerSteps, SceneErrorsNameTheKey) {
  const std::string stages =
      "[[animation.stages]]\nmotion = true\n[[animation.stages]]\nmotion = true\n"
      "[[animation.stages]]\nmotion = true\n";
  const auto error_of = [](const std::string& text) -> std::string {
    try {
      parse_scene(text, "s.toml", ".");
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  const std::string not_euler = error_of("[rotation]\naxis = [0, 0, 1]\nangle = 1\n[animation]\neuler_steps = true\n" + stages +
                                         "[[animation.stages]]\nmotion = true\n");
  EXPECT_NE(not_euler.find("animation.euler_steps: needs the rotation given as rotation.euler"), std::string::npos) << not_euler;
  const std::string three = error_of("[rotation]\neuler = { order = \"ZYX\", angles = [1, 2, 3] }\n[animation]\neuler_steps = true\n" + stages);
  EXPECT_NE(three.find("exactly four stages with motion = true"), std::string::npos) << three;
  EXPECT_NE(three.find("got 3"), std::string::npos) << three;
}

}  // namespace
}  // namespace rotviz::app
