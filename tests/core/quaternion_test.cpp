// SPDX-License-Identifier: MIT
#include "rotviz/core/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

Eigen::Vector4d as_vector(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }

/// Eigen's quaternion of A with the same sign convention (w ≥ 0).
Eigen::Vector4d reference_quaternion(const Eigen::Matrix3d& a) {
  const Eigen::Quaterniond q(a);
  Eigen::Vector4d v(q.w(), q.x(), q.y(), q.z());
  return q.w() < 0 ? Eigen::Vector4d(-v) : v;
}

TEST(Quaternion, MatchesEigenOnRandomRotations) {
  auto rng = seeded_rng(40);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const Quaternion q = quaternion_from_rotation(a);
    EXPECT_GE(q.w, 0.0);
    EXPECT_NEAR(as_vector(q).norm(), 1.0, 1e-15);
    EXPECT_TRUE(IsNear(as_vector(q), reference_quaternion(a), 1e-12));
  }
}

TEST(Quaternion, RotationMatchesEigenForNonUnitQuaternions) {
  auto rng = seeded_rng(41);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector4d v(g(rng), g(rng), g(rng), g(rng));
    for (const double scale : {1e-200, 1.0, 3.7, 1e200}) {
      const Quaternion q{scale * v(0), scale * v(1), scale * v(2), scale * v(3)};
      const Eigen::Matrix3d ref = Eigen::Quaterniond(v(0), v(1), v(2), v(3)).normalized().toRotationMatrix();
      EXPECT_TRUE(IsNear(rotation_from_nonzero_quaternion(q), ref, 1e-14)) << scale;
    }
  }
}

TEST(Quaternion, IdentityAndTinyAngle) {
  const Quaternion id = quaternion_from_rotation(Eigen::Matrix3d::Identity());
  EXPECT_TRUE(IsNear(as_vector(id), Eigen::Vector4d(1, 0, 0, 0), 0.0));
  auto rng = seeded_rng(42);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    for (const double phi : {1e-9, 1e-13}) {  // 1e-13 is below tol::zero_angle_rad: no axis
      const Eigen::Matrix3d a = reference_rotation(w, phi);
      EXPECT_TRUE(IsNear(as_vector(quaternion_from_rotation(a)), reference_quaternion(a), 1e-16));
    }
  }
}

TEST(Quaternion, HalfTurnHasZeroScalarAndCanonicalAxis) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const Eigen::Matrix3d a = exact_half_turn(w);
    ASSERT_TRUE(axis_angle_from_rotation(a).axis_sign_ambiguous);
    const Quaternion q = quaternion_from_rotation(a);
    EXPECT_NEAR(q.w, 0.0, 1e-16);
    EXPECT_GE(q.w, 0.0);
    EXPECT_TRUE(IsNear(Eigen::Vector3d(q.x, q.y, q.z), canonical(w), 1e-15));
    EXPECT_TRUE(IsNear(rotation_from_nonzero_quaternion(q), a, 1e-15));
  }
}

}  // namespace
}  // namespace rotviz::core
