// SPDX-License-Identifier: MIT
#include "rotviz/core/so3.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

TEST(So3, IdentityIsARotationWithZeroResidual) {
  const Eigen::Matrix3d i = Eigen::Matrix3d::Identity();
  EXPECT_EQ(orthogonality_residual(i), 0.0);
  EXPECT_EQ(determinant(i), 1.0);
  EXPECT_EQ(classify(i), Classification::rotation);
}

TEST(So3, DeterminantMatchesEigen) {
  auto rng = seeded_rng(1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int n = 0; n < kRandomCases; ++n) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = u(rng);
    EXPECT_NEAR(determinant(a), a.determinant(), 1e-13);
  }
}

TEST(So3, SeededRandomRotationsAreRotations) {
  auto rng = seeded_rng(2);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    EXPECT_LT(orthogonality_residual(a), 1e-14);
    EXPECT_EQ(classify(a), Classification::rotation);
  }
}

TEST(So3, ReflectionsAreReflections) {
  auto rng = seeded_rng(3);
  EXPECT_EQ(classify(-Eigen::Matrix3d::Identity()), Classification::reflection);
  EXPECT_EQ(classify(Eigen::Vector3d(1, 1, -1).asDiagonal().toDenseMatrix()), Classification::reflection);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d u = random_unit_vector(rng);
    const Eigen::Matrix3d householder = Eigen::Matrix3d::Identity() - 2.0 * u * u.transpose();
    EXPECT_EQ(classify(householder), Classification::reflection);
    EXPECT_EQ(classify(random_rotation(rng) * householder), Classification::reflection);
  }
}

TEST(So3, SevenSignificantDigitsStillARotation) {
  auto rng = seeded_rng(4);
  for (int n = 0; n < kRandomCases; ++n) {
    Eigen::Matrix3d a = random_rotation(rng);
    for (int i = 0; i < 9; ++i) {
      double& x = a(i / 3, i % 3);
      if (x == 0.0) continue;
      const double scale = std::pow(10.0, 6 - std::floor(std::log10(std::abs(x))));
      x = std::round(x * scale) / scale;  // 7 significant digits, as typed by a person
    }
    ASSERT_LT(orthogonality_residual(a), 1e-6);
    EXPECT_EQ(classify(a), Classification::rotation);
  }
}

TEST(So3, Noise1e12StillARotation) {
  auto rng = seeded_rng(5);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = with_noise(random_rotation(rng), 1e-12, rng);
    EXPECT_GT(orthogonality_residual(a), 0.0);
    EXPECT_EQ(classify(a), Classification::rotation);
  }
}

TEST(So3, Noise1e6IsNotOrthogonalByDefault) {
  auto rng = seeded_rng(6);
  int cases = 0;
  for (int n = 0; n < 200; ++n) {
    const Eigen::Matrix3d r = random_rotation(rng);
    const Eigen::Matrix3d a = with_noise(r, 1e-6, rng);
    if (orthogonality_residual(a) <= 1e-6) continue;  // rare: the noise happened to be a rotation
    ++cases;
    EXPECT_EQ(classify(a), Classification::not_orthogonal);
    // ... unless the caller raises the tolerance ...
    EXPECT_EQ(classify(a, OrthogonalityTolerance{1e-4, 1e-4}), Classification::rotation);
    // ... or asks for the nearest rotation.
    const Eigen::Matrix3d p = nearest_rotation(a);
    EXPECT_LT(orthogonality_residual(p), 1e-14);
    EXPECT_NEAR(determinant(p), 1.0, 1e-14);
    EXPECT_TRUE(IsNear(p, r, 1e-5));
  }
  EXPECT_GT(cases, 150);  // the branch this test is named for is the common one
}

TEST(So3, NonFiniteIsNotOrthogonal) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(classify(a), Classification::not_orthogonal);
  a(1, 2) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(classify(a), Classification::not_orthogonal);
}

TEST(So3, ToString) {
  EXPECT_STREQ(to_string(Classification::rotation), "rotation");
  EXPECT_STREQ(to_string(Classification::reflection), "reflection");
  EXPECT_STREQ(to_string(Classification::not_orthogonal), "not_orthogonal");
}

TEST(So3, NearestRotationIsPolarFactorAndFixesRotations) {
  auto rng = seeded_rng(7);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Matrix3d r = random_rotation(rng);
    EXPECT_TRUE(IsNear(nearest_rotation(r), r, 1e-14));
    // A = R S with S symmetric positive definite: the nearest rotation is R.
    const Eigen::Vector3d d(0.5, 1.0, 3.0);
    const Eigen::Matrix3d q = random_rotation(rng);
    const Eigen::Matrix3d s = q * d.asDiagonal() * q.transpose();
    EXPECT_TRUE(IsNear(nearest_rotation(r * s), r, 1e-12));
  }
  // A reflection's nearest rotation has det +1.
  EXPECT_NEAR(determinant(nearest_rotation(-Eigen::Matrix3d::Identity())), 1.0, 1e-15);
}

}  // namespace
}  // namespace rotviz::core
