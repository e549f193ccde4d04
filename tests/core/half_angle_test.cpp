// SPDX-License-Identifier: MIT
/// tests/core/half_angle_test.cpp — issue 24 in core: quarter turns exact (exact_trig.hpp), and
/// φ, ω, b, q from the input's own half-angle (spec.hpp quaternion_from_spec, analyze's
/// given_half_angle) against long double, near π over random axes, within the accuracy analyze
/// claims; from A alone, the (much larger) accuracy it claims instead.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/exact_trig.hpp"
#include "rotviz/core/spec.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;
using ld = long double;
const ld kPiL = 3.141592653589793238462643383279502884L;

TEST(ExactTrig, QuarterTurnsAreExact) {
  const struct {
    double k, sin, cos, one_minus_cos;
  } rows[] = {{0, 0, 1, 0}, {1, 1, 0, 1}, {2, 0, -1, 2}, {3, -1, 0, 1}, {4, 0, 1, 0}, {-1, -1, 0, 1},
              {-2, 0, -1, 2}, {-3, 1, 0, 1}, {1000001, 1, 0, 1}};
  for (const auto& r : rows) {
    const SinCos t = sin_cos(quarter_turns_rad(r.k));
    EXPECT_EQ(t.sin, r.sin) << r.k;
    EXPECT_EQ(t.cos, r.cos) << r.k;
    EXPECT_EQ(t.one_minus_cos, r.one_minus_cos) << r.k;
  }
  // Next to a quarter turn nothing is snapped: one ulp off fl(π/2) has cos = 6.1e-17 + 2.2e-16.
  const double off = std::nextafter(quarter_turns_rad(1), 2.0);
  EXPECT_NEAR(sin_cos(off).cos, std::cos(off), 0.0);
  EXPECT_NE(sin_cos(off).cos, 0.0);
  // The notes' turns as matrices: R_z(π) R_y(π) R_x(π) = I and 2π about any axis is I, exactly.
  const double pi = quarter_turns_rad(2);
  EXPECT_EQ(rotation_from_euler(*parse_euler_order("ZYX").order, {pi, pi, pi}), Eigen::Matrix3d::Identity());
  EXPECT_EQ(matrix_from_spec(AxisAngleSpec{Eigen::Vector3d(1, 2, 3), quarter_turns_rad(4)}), Eigen::Matrix3d::Identity());
}

TEST(HalfAngle, QuaternionFromEverySpecThatHasOne) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const double quarter = quarter_turns_rad(1);
  for (const RotationSpec& spec : {RotationSpec{AxisAngleSpec{2.0 * z, quarter}}, RotationSpec{RotvecSpec{quarter * z}},
                                   RotationSpec{GibbsSpec{z}}, RotationSpec{QuaternionSpec{3.0, 0.0, 0.0, 3.0}},
                                   RotationSpec{QuaternionSpec{-3.0, 0.0, 0.0, -3.0}}}) {
    const auto q = quaternion_from_spec(spec);
    ASSERT_TRUE(q);
    EXPECT_NEAR(q->w, std::sqrt(0.5), 2.3e-16);
    EXPECT_NEAR(q->z, std::sqrt(0.5), 2.3e-16);
    EXPECT_EQ(q->x, 0.0);
  }
  EXPECT_FALSE(quaternion_from_spec(MatrixSpec{}));
  EXPECT_FALSE(quaternion_from_spec(EulerSpec{}));
  // A half turn from the input is exactly w = 0; 1e308-sized Gibbs vectors keep their direction.
  EXPECT_EQ(quaternion_from_spec(AxisAngleSpec{z, quarter_turns_rad(2)})->w, 0.0);
  const auto huge = quaternion_from_spec(GibbsSpec{Eigen::Vector3d(1.5e308, 0, 1.5e308)});
  EXPECT_NEAR(huge->w, 0.0, 1e-300);
  EXPECT_NEAR(huge->x, std::sqrt(0.5), 2.3e-16);
}

/// b = tan(φ/2) ω of the given double φ and axis, in long double.
Eigen::Matrix<ld, 3, 1> reference_gibbs(const Eigen::Vector3d& axis, double phi) {
  const Eigen::Matrix<ld, 3, 1> u = axis.cast<ld>() / std::sqrt(axis.cast<ld>().squaredNorm());
  return std::tan(static_cast<ld>(phi) / 2) * u;
}

TEST(HalfAngle, GibbsNearPiOverRandomAxesIsWithinTheClaim) {
  auto rng = seeded_rng(2424);
  for (int n = 0; n < 400; ++n) {
    const Eigen::Vector3d axis = random_unit_vector(rng) * random_angle(rng, 0.1, 10.0);
    const double delta = std::pow(10.0, -random_angle(rng, 3.0, 14.5));  // π − φ from 1e-3 to 3e-15
    const double phi = static_cast<double>(kPiL - delta);
    const AxisAngleSpec spec{axis, phi};
    const Eigen::Matrix3d a = matrix_from_spec(spec);
    const Eigen::Matrix<ld, 3, 1> b = reference_gibbs(axis, phi);
    // From the input's half-angle: a few ε.
    const RotationAnalysis r = analyze(a, std::nullopt, {}, quaternion_from_spec(spec));
    ASSERT_TRUE(r.gibbs) << n;
    EXPECT_STREQ(r.half_angle_source, "input");
    const ld error = (r.gibbs->cast<ld>() - b).norm() / b.norm();
    EXPECT_LE(error, static_cast<ld>(*r.gibbs_relative_accuracy)) << n << " π − φ = " << delta;
    EXPECT_LE(*r.gibbs_relative_accuracy, 1e-15);
    EXPECT_LE(std::abs(static_cast<ld>(r.quaternion->w) - std::cos(static_cast<ld>(phi) / 2)) /
                  std::cos(static_cast<ld>(phi) / 2), static_cast<ld>(*r.gibbs_relative_accuracy));
    // From A alone: about ε/(π − φ), and within what it claims.
    const RotationAnalysis m = analyze(a);
    EXPECT_STREQ(m.half_angle_source, "matrix");
    if (!m.gibbs) continue;  // within A's rounding of a half turn
    const ld matrix_error = (m.gibbs->cast<ld>() - b).norm() / b.norm();
    EXPECT_LE(matrix_error, static_cast<ld>(*m.gibbs_relative_accuracy)) << n << " π − φ = " << delta;
    EXPECT_GE(*m.gibbs_relative_accuracy, 0.5 * tol::rounding / delta);
  }
}

}  // namespace
}  // namespace rotviz::core
