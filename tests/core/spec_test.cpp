// SPDX-License-Identifier: MIT
#include "rotviz/core/spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The reason matrix_from_spec throws, or "" when it does not.
std::string reason_of(const RotationSpec& spec) {
  try {
    matrix_from_spec(spec);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

TEST(Spec, EveryKindMatchesAnIndependentReference) {
  const Eigen::Vector3d w = Eigen::Vector3d(1, -2, 2) / 3.0;
  const double phi = 1.1;
  const Eigen::Matrix3d ref = reference_rotation(w, phi);

  MatrixSpec m;
  for (int i = 0; i < 9; ++i) m.row_major[static_cast<std::size_t>(i)] = ref(i / 3, i % 3);
  EXPECT_TRUE(IsNear(matrix_from_spec(m), ref, 0.0));
  EXPECT_TRUE(IsNear(matrix_from_spec(AxisAngleSpec{4.0 * w, phi}), ref, 1e-15));
  EXPECT_TRUE(IsNear(matrix_from_spec(GibbsSpec{std::tan(phi / 2) * w}), ref, 1e-15));
  const Eigen::Quaterniond q(Eigen::AngleAxisd(phi, w));
  EXPECT_TRUE(IsNear(matrix_from_spec(QuaternionSpec{2 * q.w(), 2 * q.x(), 2 * q.y(), 2 * q.z()}), ref, 1e-15));
  EXPECT_TRUE(IsNear(matrix_from_spec(RotvecSpec{phi * w}), ref, 1e-15));
  const Eigen::Matrix3d zxz = reference_rotation(Eigen::Vector3d::UnitZ(), 0.3) *
                              reference_rotation(Eigen::Vector3d::UnitX(), 0.4) *
                              reference_rotation(Eigen::Vector3d::UnitZ(), 0.5);
  EXPECT_TRUE(IsNear(matrix_from_spec(EulerSpec{"ZXZ", {0.3, 0.4, 0.5}}), zxz, 1e-15));
}

TEST(Spec, AMatrixSpecIsNotValidatedAsARotation) {
  MatrixSpec m{{1, 2, 3, 4, 5, 6, 7, 8, 9}};
  EXPECT_EQ(reason_of(m), "");
  EXPECT_EQ(matrix_from_spec(m)(1, 0), 4.0);  // row-major
  EXPECT_EQ(reason_of(MatrixSpec{{-1, 0, 0, 0, -1, 0, 0, 0, -1}}), "");
}

TEST(Spec, NonFiniteValuesAreRejectedInEveryKind) {
  for (const double bad : {kNaN, kInf, -kInf}) {
    EXPECT_EQ(reason_of(MatrixSpec{{1, 0, 0, 0, 1, 0, 0, 0, bad}}), "value is not finite");
    EXPECT_EQ(reason_of(AxisAngleSpec{{bad, 0, 1}, 1.0}), "value is not finite");
    EXPECT_EQ(reason_of(AxisAngleSpec{{0, 0, 1}, bad}), "value is not finite");
    EXPECT_EQ(reason_of(GibbsSpec{{0, bad, 0}}), "value is not finite");
    EXPECT_EQ(reason_of(QuaternionSpec{1, 0, bad, 0}), "value is not finite");
    EXPECT_EQ(reason_of(RotvecSpec{{0, 0, bad}}), "value is not finite");
    EXPECT_EQ(reason_of(EulerSpec{"XYZ", {0, bad, 0}}), "value is not finite");
  }
}

TEST(Spec, ZeroAxisAndZeroQuaternionAreRejected) {
  EXPECT_EQ(reason_of(AxisAngleSpec{Eigen::Vector3d::Zero(), 1.0}), "axis is the zero vector");
  EXPECT_EQ(reason_of(QuaternionSpec{0, 0, 0, 0}), "quaternion is zero");
  EXPECT_EQ(reason_of(QuaternionSpec{-0.0, 0, 0, 0}), "quaternion is zero");
  // Tiny but non-zero is a direction: accepted.
  EXPECT_EQ(reason_of(AxisAngleSpec{{1e-300, 0, 0}, 1.0}), "");
  EXPECT_EQ(reason_of(QuaternionSpec{0, 0, 1e-300, 0}), "");
  // Zero rotation vector is the identity, not an error.
  EXPECT_TRUE(IsNear(matrix_from_spec(RotvecSpec{}), Eigen::Matrix3d::Identity(), 0.0));
}

TEST(Spec, BadEulerOrdersAreRejectedWithTheirReason) {
  EXPECT_EQ(reason_of(EulerSpec{"XXY", {0, 0, 0}}), "unknown Euler order \"XXY\": two consecutive axes are equal");
  EXPECT_EQ(reason_of(EulerSpec{"xy", {0, 0, 0}}), "unknown Euler order \"xy\": it must have exactly 3 letters");
  EXPECT_EQ(reason_of(EulerSpec{"ABC", {0, 0, 0}}), "unknown Euler order \"ABC\": letters must be X, Y or Z");
}

TEST(Spec, InvalidInputIsAnInvalidArgument) {
  EXPECT_THROW(matrix_from_spec(QuaternionSpec{0, 0, 0, 0}), std::invalid_argument);
}

}  // namespace
}  // namespace rotviz::core
