// SPDX-License-Identifier: MIT
#include "rotviz/core/path.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(Path, BothPathsRunFromIdentityToA) {
  auto rng = seeded_rng(70);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const GeodesicPath geodesic(a);
    const auto cayley = CayleyLinearPath::from_rotation(a);
    ASSERT_TRUE(cayley);
    EXPECT_TRUE(IsNear(geodesic.at(0.0), Eigen::Matrix3d::Identity(), 0.0));
    EXPECT_TRUE(IsNear(cayley->at(0.0), Eigen::Matrix3d::Identity(), 0.0));
    EXPECT_TRUE(IsNear(geodesic.at(1.0), a, 1e-14));
    EXPECT_TRUE(IsNear(cayley->at(1.0), a, 1e-10));  // |b| may be large for φ near π
  }
}

TEST(Path, AngleAtIsTheAngleOfTheMatrixAtTAboutTheSameAxis) {
  auto rng = seeded_rng(71);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 0.1, kPi - 0.1);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const GeodesicPath geodesic(a);
    const CayleyLinearPath cayley = *CayleyLinearPath::from_rotation(a);
    for (const double t : {0.1, 0.25, 0.5, 0.9}) {
      EXPECT_NEAR(geodesic.angle_at(t), t * phi, 1e-14);
      EXPECT_NEAR(cayley.angle_at(t), 2.0 * std::atan(t * std::tan(phi / 2)), 1e-14);
      // Independent: extract the angle and axis of each A(t).
      const AxisAngle g = axis_angle_from_rotation(geodesic.at(t));
      const AxisAngle c = axis_angle_from_rotation(cayley.at(t));
      EXPECT_NEAR(g.angle_rad, geodesic.angle_at(t), 1e-13);
      EXPECT_NEAR(c.angle_rad, cayley.angle_at(t), 1e-13);
      EXPECT_TRUE(IsNear(*g.axis, w, 1e-12));
      EXPECT_TRUE(IsNear(*c.axis, w, 1e-12));
    }
    // They turn at different rates: Cayley-linear is ahead at t = ½ (tan is convex on [0, π/2)).
    EXPECT_GT(cayley.angle_at(0.5), geodesic.angle_at(0.5));
  }
}

TEST(Path, HalfTurnHasAGeodesicButNoCayleyLinearPath) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const Eigen::Matrix3d a = exact_half_turn(w);
    ASSERT_TRUE(axis_angle_from_rotation(a).axis_sign_ambiguous);
    EXPECT_FALSE(CayleyLinearPath::from_rotation(a));
    const GeodesicPath geodesic(a);
    EXPECT_TRUE(IsNear(geodesic.at(1.0), a, 1e-15));
    EXPECT_TRUE(IsNear(geodesic.at(0.5), reference_rotation(canonical(w), kPi / 2), 1e-15));
  }
}

TEST(Path, IdentityAndTinyAngle) {
  const GeodesicPath id(Eigen::Matrix3d::Identity());
  EXPECT_TRUE(IsNear(id.at(0.5), Eigen::Matrix3d::Identity(), 0.0));
  EXPECT_EQ(id.angle_at(0.5), 0.0);
  const Eigen::Matrix3d a = reference_rotation(Eigen::Vector3d::UnitY(), 1e-13);  // no axis
  EXPECT_TRUE(IsNear(GeodesicPath(a).at(1.0), a, 1e-16));
  EXPECT_TRUE(IsNear(CayleyLinearPath::from_rotation(a)->at(1.0), Eigen::Matrix3d::Identity(), 1e-12));
}

}  // namespace
}  // namespace rotviz::core
