// SPDX-License-Identifier: MIT
#include "rotviz/core/axis_angle.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotviz/core/cayley.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(AxisAngle, IdentityHasAngleZeroAndNoAxis) {
  const AxisAngle aa = axis_angle_from_rotation(Eigen::Matrix3d::Identity());
  EXPECT_EQ(aa.angle_rad, 0.0);
  EXPECT_FALSE(aa.axis);
  EXPECT_FALSE(aa.axis_sign_ambiguous);
}

TEST(AxisAngle, TinyAngleStillHasItsAxis) {
  auto rng = seeded_rng(20);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const AxisAngle aa = axis_angle_from_rotation(reference_rotation(w, 1e-9));
    ASSERT_TRUE(aa.axis) << "1e-9 is above tol::zero_angle_rad: the axis must exist";
    EXPECT_FALSE(aa.axis_sign_ambiguous);
    EXPECT_NEAR(aa.angle_rad, 1e-9, 1e-15);
    // Relative axis error ≈ 1e-16/φ = 1e-7.
    EXPECT_TRUE(IsNear(*aa.axis, w, 1e-6));
  }
}

TEST(AxisAngle, SeededRandomMatchesTheGeneratingAxisAndAngle) {
  auto rng = seeded_rng(21);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 1e-6, kPi - 1e-6);
    const AxisAngle aa = axis_angle_from_rotation(reference_rotation(w, phi));
    ASSERT_TRUE(aa.axis);
    EXPECT_FALSE(aa.axis_sign_ambiguous);
    EXPECT_NEAR(aa.angle_rad, phi, 1e-14);
    // Both branches (vee for φ ≤ π/2, symmetric part beyond) are accurate to ~1e-16/sin-ish.
    EXPECT_TRUE(IsNear(*aa.axis, w, 1e-9)) << "φ = " << phi;
  }
}

TEST(AxisAngle, AgreesWithEigenAngleAxisOnRandomRotations) {
  auto rng = seeded_rng(22);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const Eigen::AngleAxisd ref(a);
    const AxisAngle aa = axis_angle_from_rotation(a);
    ASSERT_TRUE(aa.axis);
    EXPECT_NEAR(aa.angle_rad, ref.angle(), 1e-13);
    EXPECT_TRUE(IsNear(*aa.axis, ref.axis(), 1e-10));
  }
}

TEST(AxisAngle, BranchesAgreeAcrossHalfPi) {
  auto rng = seeded_rng(23);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const AxisAngle below = axis_angle_from_rotation(reference_rotation(w, kPi / 2 - 1e-12));
    const AxisAngle above = axis_angle_from_rotation(reference_rotation(w, kPi / 2 + 1e-12));
    ASSERT_TRUE(below.axis && above.axis);
    EXPECT_TRUE(IsNear(*below.axis, *above.axis, 1e-14));
  }
}

TEST(AxisAngle, HalfTurnExactlyTakesTheCanonicalSign) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    for (const Eigen::Matrix3d& a : {exact_half_turn(w), reference_rotation(w, kPi)}) {
      const AxisAngle aa = axis_angle_from_rotation(a);
      ASSERT_TRUE(aa.axis_sign_ambiguous) << "φ = π must take the half-turn branch, ω = " << w.transpose();
      ASSERT_TRUE(aa.axis);
      EXPECT_NEAR(aa.angle_rad, kPi, 1e-15);
      EXPECT_TRUE(IsNear(*aa.axis, canonical(w), 1e-15));
      // Both signs reproduce A.
      EXPECT_TRUE(IsNear(rotation_from_axis_angle(*aa.axis, aa.angle_rad), a, 1e-15));
      EXPECT_TRUE(IsNear(rotation_from_axis_angle(-*aa.axis, aa.angle_rad), a, 1e-15));
    }
  }
}

TEST(AxisAngle, HalfTurnAboutXYDiagonal) {
  Eigen::Matrix3d a;
  a << 0, 1, 0,
       1, 0, 0,
       0, 0, -1;  // 180° about (1, 1, 0)/√2
  const AxisAngle aa = axis_angle_from_rotation(a);
  ASSERT_TRUE(aa.axis_sign_ambiguous);
  EXPECT_EQ(aa.angle_rad, kPi);
  EXPECT_TRUE(IsNear(*aa.axis, Eigen::Vector3d(1, 1, 0).normalized(), 1e-16));
}

TEST(AxisAngle, HalfTurnCanonicalSignSkipsZeroComponents) {
  const Eigen::Vector3d w = Eigen::Vector3d(0, -1, 1).normalized();
  const AxisAngle aa = axis_angle_from_rotation(reference_rotation(w, kPi));
  ASSERT_TRUE(aa.axis_sign_ambiguous);
  EXPECT_TRUE(IsNear(*aa.axis, Eigen::Vector3d(0, 1, -1).normalized(), 1e-15));
}

TEST(AxisAngle, NearHalfTurnFollowsTheSkewPartSign) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const double phi = kPi - 1e-9;
    const AxisAngle aa = axis_angle_from_rotation(reference_rotation(w, phi));
    ASSERT_FALSE(aa.axis_sign_ambiguous) << "π − 1e-9 must not be a half turn, ω = " << w.transpose();
    ASSERT_TRUE(aa.axis);
    EXPECT_NEAR(aa.angle_rad, phi, 1e-15);
    EXPECT_TRUE(IsNear(*aa.axis, w, 1e-15));  // the sign of w, even where canonical(w) = −w
  }
}

TEST(AxisAngle, RodriguesMatchesEigenForAnyRealAngle) {
  auto rng = seeded_rng(24);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, -20.0, 20.0);
    EXPECT_TRUE(IsNear(rotation_from_axis_angle(w, phi), reference_rotation(w, phi), 1e-14));
  }
}

TEST(AxisAngle, CayleyTanHalfFormMatchesRodrigues) {
  auto rng = seeded_rng(25);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, -3.0, 3.0);
    const auto a = rotation_from_axis_angle_cayley(w, phi);
    ASSERT_TRUE(a);
    EXPECT_TRUE(IsNear(*a, rotation_from_axis_angle(w, phi), 1e-12)) << phi;
  }
}

TEST(AxisAngle, CayleyTanHalfFormDoesNotExistAtHalfTurns) {
  const Eigen::Vector3d w = Eigen::Vector3d::UnitZ();
  for (const double phi : {kPi, -kPi, 3 * kPi}) {
    EXPECT_FALSE(rotation_from_axis_angle_cayley(w, phi)) << phi;
  }
  const auto near = rotation_from_axis_angle_cayley(w, kPi - 1e-9);
  ASSERT_TRUE(near);
  EXPECT_TRUE(IsNear(*near, reference_rotation(w, kPi - 1e-9), 1e-6));
}

TEST(AxisAngle, RotvecAndGibbs) {
  EXPECT_TRUE(IsNear(rotation_from_rotvec(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity(), 0.0));
  const Eigen::Vector3d r(0.3, -0.4, 1.2);
  EXPECT_TRUE(IsNear(rotation_from_rotvec(r), reference_rotation(r.normalized(), r.norm()), 1e-15));

  const Eigen::Vector3d w = Eigen::Vector3d(2, -1, 2) / 3.0;
  const auto b = gibbs_from_axis_angle(AxisAngle{1.0, w, false});
  ASSERT_TRUE(b);
  EXPECT_TRUE(IsNear(*b, std::tan(0.5) * w, 1e-16));
  EXPECT_TRUE(IsNear(*gibbs_from_axis_angle(AxisAngle{}), Eigen::Vector3d::Zero(), 0.0));
  EXPECT_FALSE(gibbs_from_axis_angle(AxisAngle{kPi, w, true}));
}

}  // namespace
}  // namespace rotviz::core
