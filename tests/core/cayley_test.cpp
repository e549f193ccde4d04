// SPDX-License-Identifier: MIT
#include "rotviz/core/cayley.hpp"

#include <gtest/gtest.h>

#include <Eigen/SVD>

#include <cmath>
#include <string>

#include "rotviz/core/axis_angle.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(Cayley, HatIsTheCrossProductEq17AndVeeInvertsIt) {
  auto rng = seeded_rng(10);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d b = 3.0 * random_unit_vector(rng);
    const Eigen::Vector3d v = random_unit_vector(rng);
    EXPECT_TRUE(IsNear(hat(b) * v, b.cross(v), 1e-15));
    EXPECT_TRUE(IsNear(hat(b) + hat(b).transpose(), Eigen::Matrix3d::Zero(), 0.0));
    EXPECT_TRUE(IsNear(vee(hat(b)), b, 0.0));
  }
}

TEST(Cayley, Eq1OfRandomRotationIsTanHalfAngleOmegaHat) {
  auto rng = seeded_rng(11);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 0.0, kPi - 0.05);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const CayleyResult r = cayley_from_orthogonal(a);
    ASSERT_TRUE(r.matrix) << r.why_not;
    EXPECT_EQ(r.why_not, nullptr);
    EXPECT_TRUE(IsNear(*r.matrix + r.matrix->transpose(), Eigen::Matrix3d::Zero(), 1e-12));  // eq. (3)
    EXPECT_TRUE(IsNear(*r.matrix, std::tan(phi / 2) * hat(w), 1e-11));                     // §4
  }
}

TEST(Cayley, Eq4AndTheOtherOrderBothGiveA) {
  auto rng = seeded_rng(12);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const CayleyResult r = cayley_from_orthogonal(a);
    if (!r.matrix) continue;  // a random rotation is a half turn with probability 0
    const double scale = 1.0 + r.matrix->squaredNorm();  // conditioning of I − B grows with |b|²
    EXPECT_TRUE(IsNear(rotation_from_cayley_eq4(*r.matrix), a, 1e-13 * scale));
    EXPECT_TRUE(IsNear(rotation_from_cayley_other_order(*r.matrix), a, 1e-13 * scale));
  }
}

TEST(Cayley, GibbsClosedFormMatchesEq4Literally) {
  auto rng = seeded_rng(13);
  for (int n = 0; n < kRandomCases; ++n) {
    const double magnitude = std::pow(10.0, random_angle(rng, -9.0, 3.0));
    const Eigen::Vector3d b = magnitude * random_unit_vector(rng);
    EXPECT_TRUE(IsNear(rotation_from_gibbs(b), rotation_from_cayley_eq4(hat(b)), 1e-12));
  }
}

TEST(Cayley, GibbsOfHugeMagnitudeIsAlmostAHalfTurnAndFinite) {
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, 2) / 3.0;
  for (const double m : {1e8, 1e100, 1e200, 1e300}) {
    const Eigen::Matrix3d a = rotation_from_gibbs(m * w);
    ASSERT_TRUE(a.allFinite()) << m;
    EXPECT_TRUE(IsNear(a, exact_half_turn(w), 1e-7)) << m;
  }
}

TEST(Cayley, IdentityHasZeroB) {
  const CayleyResult r = cayley_from_orthogonal(Eigen::Matrix3d::Identity());
  ASSERT_TRUE(r.matrix);
  EXPECT_TRUE(IsNear(*r.matrix, Eigen::Matrix3d::Zero(), 0.0));
  EXPECT_TRUE(IsNear(rotation_from_gibbs(Eigen::Vector3d::Zero()), Eigen::Matrix3d::Identity(), 0.0));
}

TEST(Cayley, TinyAngleBIsHalfAngleOmegaHat) {
  auto rng = seeded_rng(14);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const Eigen::Matrix3d a = reference_rotation(w, 1e-9);
    const CayleyResult r = cayley_from_orthogonal(a);
    ASSERT_TRUE(r.matrix);
    EXPECT_TRUE(IsNear(*r.matrix, 0.5e-9 * hat(w), 1e-16));
  }
}

TEST(Cayley, ReflectionHasNoCayleyMatrix) {
  auto rng = seeded_rng(15);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Matrix3d a = -random_rotation(rng);
    const CayleyResult r = cayley_from_orthogonal(a);
    ASSERT_FALSE(r.matrix);
    EXPECT_EQ(std::string(r.why_not).rfind("det = -1", 0), 0u) << r.why_not;
  }
}

TEST(Cayley, HalfTurnHasNoCayleyMatrix) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    for (const Eigen::Matrix3d& a : {exact_half_turn(w), reference_rotation(w, kPi)}) {
      const CayleyResult r = cayley_from_orthogonal(a);
      ASSERT_FALSE(r.matrix) << w.transpose();
      EXPECT_EQ(std::string(r.why_not).rfind("φ = π", 0), 0u) << r.why_not;
    }
  }
}

TEST(Cayley, NearHalfTurnHasAHugeButAccurateB) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const double phi = kPi - 1e-9;
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const CayleyResult r = cayley_from_orthogonal(a);
    ASSERT_TRUE(r.matrix) << "π − 1e-9 must still have a Cayley matrix: " << r.why_not;
    const Eigen::Matrix3d expected = std::tan(phi / 2) * hat(w);  // entries ~2e9
    // Relative 1e-6: A + I has condition 2/(π − φ) = 2e9, and π − φ itself is carried by
    // off-diagonal entries of size 1e-9 with 1e-16 rounding (relative 1e-7).
    EXPECT_TRUE(IsNear(*r.matrix, expected, 1e-6 * expected.norm()));
  }
}

}  // namespace
}  // namespace rotviz::core
