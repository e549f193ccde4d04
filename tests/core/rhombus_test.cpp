// SPDX-License-Identifier: MIT
#include "rotviz/core/rhombus.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(Rhombus, SeededRandomIdentitiesOfSection2And4) {
  auto rng = seeded_rng(60);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 1e-3, kPi - 1e-3);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const Eigen::Vector3d v0 = 2.5 * random_unit_vector(rng);
    const Rhombus r = rhombus_for_point(a, v0);
    ASSERT_TRUE(r.angle_rad) << r.angle_undefined_reason;
    const Eigen::Vector3d b = std::tan(phi / 2) * w;
    EXPECT_TRUE(IsNear(r.v1, a * v0, 1e-15));
    EXPECT_NEAR(r.v1.norm(), v0.norm(), 1e-14);                // §1
    EXPECT_NEAR(r.d_plus.dot(r.d_minus), 0.0, 1e-13);          // §2: diagonals orthogonal
    EXPECT_TRUE(IsNear(r.d_minus, b.cross(r.d_plus), 1e-11));  // d⁻ = B d⁺
    EXPECT_NEAR(r.v0_star->dot(w), 0.0, 1e-14);                // in D
    EXPECT_NEAR(r.v1_star->dot(w), 0.0, 1e-14);
    EXPECT_NEAR(r.v0_star->norm(), r.v1_star->norm(), 1e-14);  // a rhombus
    EXPECT_TRUE(IsNear(*r.v1_star - *r.v0_star, b.cross(*r.v1_star + *r.v0_star), 1e-11));  // eq. (19), corrected
    EXPECT_NEAR(*r.angle_rad, phi, 1e-12);                     // tan(φ/2) relation
  }
}

TEST(Rhombus, HalfTurnRecoversPi) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const Eigen::Matrix3d a = exact_half_turn(w);
    ASSERT_TRUE(axis_angle_from_rotation(a).axis_sign_ambiguous);
    const Eigen::Vector3d v0 = Eigen::Vector3d(0.3, -1.1, 0.7);
    const Rhombus r = rhombus_for_point(a, v0);
    ASSERT_TRUE(r.angle_rad) << r.angle_undefined_reason;
    EXPECT_TRUE(IsNear(*r.v1_star, -*r.v0_star, 1e-15));  // the rhombus is flat: d⁺ ∥ ω
    EXPECT_NEAR(*r.angle_rad, kPi, 1e-15);
  }
}

TEST(Rhombus, PointOnTheAxisHasNoAngle) {
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Matrix3d a = reference_rotation(w, 1.0);
  for (const Eigen::Vector3d& v0 : {Eigen::Vector3d(2.0 * w), Eigen::Vector3d::Zero().eval()}) {
    const Rhombus r = rhombus_for_point(a, v0);
    ASSERT_FALSE(r.angle_rad) << "v0 on the axis must take the undefined branch";
    EXPECT_EQ(std::string(r.angle_undefined_reason), "v0 lies on the rotation axis: its projection onto D is zero");
    EXPECT_TRUE(IsNear(r.d_minus, Eigen::Vector3d::Zero(), 1e-15));
  }
}

TEST(Rhombus, IdentityHasNoPlane) {
  const Rhombus r = rhombus_for_point(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 2, 3));
  ASSERT_FALSE(r.v0_star);
  EXPECT_FALSE(r.angle_rad);
  EXPECT_EQ(std::string(r.angle_undefined_reason), "φ = 0: there is no axis, so the plane D is not determined");
  EXPECT_TRUE(IsNear(r.d_plus, Eigen::Vector3d(2, 4, 6), 0.0));
}

}  // namespace
}  // namespace rotviz::core
