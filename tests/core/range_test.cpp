// SPDX-License-Identifier: MIT
// Every input form at every finite magnitude (1e-300, 1e-200, 1, 1e200, 1e300, subnormal)
// against answers computed independently here in long double from closed forms, and the
// examples of issue 12 one by one. The code under test works in double; nothing below calls it
// to make an expected value.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "rotviz/core/analysis.hpp"
#include "rotviz/core/spec.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;
using ld = long double;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSubnormal = 1e-310;  // below DBL_MIN = 2.2e-308
const double kScales[] = {1e-300, 1e-200, 1.0, 1e200, 1e300, kSubnormal};

/// The exact unit vector of (x, y, z), in long double (no scaling needed: long double's range
/// reaches 1e4932, so x² never overflows or underflows here).
Eigen::Vector3d exact_unit(ld x, ld y, ld z) {
  const ld n = std::sqrt(x * x + y * y + z * z);
  return {static_cast<double>(x / n), static_cast<double>(y / n), static_cast<double>(z / n)};
}

RotationAnalysis analyze_spec(const RotationSpec& spec, const std::optional<Eigen::Vector3d>& point = std::nullopt) {
  return analyze(matrix_from_spec(spec), point);
}

/// v/|v| without the underflow of the plain norm (the test's own, independent of core's).
Eigen::Vector3d direction(const Eigen::Vector3d& v) { return (v / v.cwiseAbs().maxCoeff()).normalized(); }

/// rel relative, but never below the spacing of subnormal numbers (4.9e-324) a few times over.
double tol_for(double x, double rel) { return std::max(rel * std::abs(x), 8 * std::numeric_limits<double>::denorm_min()); }

/// φ to `rel` relative (or exactly), ω to `axis_tol`, and every output agreeing with them.
void expect_rotation(const RotationAnalysis& r, double phi, const Eigen::Vector3d& w, double rel, double axis_tol) {
  ASSERT_EQ(r.classification, Classification::rotation);
  ASSERT_TRUE(r.angle_rad && r.axis);
  EXPECT_NEAR(*r.angle_rad, phi, tol_for(phi, rel)) << "φ";
  EXPECT_TRUE(IsNear(*r.axis, w, axis_tol)) << "ω";
  if (r.gibbs) {
    const double t = std::tan(0.5 * phi);
    EXPECT_TRUE(IsNear(direction(*r.gibbs), w, axis_tol + rel)) << "b = tan(φ/2) ω";
    EXPECT_NEAR(r.gibbs->dot(w) / t, 1.0, axis_tol + rel) << "|b| = tan(φ/2)";
  }
  const Eigen::Vector3d qv(r.quaternion->x, r.quaternion->y, r.quaternion->z);
  EXPECT_TRUE(IsNear(direction(qv), w, axis_tol + rel)) << "q = (cos φ/2, sin φ/2 ω)";
  EXPECT_NEAR(qv.dot(w) / std::sin(0.5 * phi), 1.0, axis_tol + rel) << "|q_v| = sin(φ/2)";
}

// ---- Axis and angle: the axis at every magnitude, the angle tiny. -------------------------------

TEST(Range, AxisOfEveryMagnitudeIsNormalisedAfterScaling) {
  for (const double s : kScales) {
    const RotationAnalysis r = analyze_spec(AxisAngleSpec{s * Eigen::Vector3d(1, 2, 3), 50 * kDeg});
    // A subnormal axis has fewer digits: 3e-310 holds ~14 of them.
    const double axis_tol = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, 50 * kDeg, exact_unit(1, 2, 3), 1e-15, axis_tol);
  }
}

TEST(Range, TinyAnglesKeepTheirRelativeAccuracy) {
  for (const double phi : {1e-300, 1e-200, 1e-160, 1e-12, kSubnormal}) {
    const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d(1, 2, 3), phi});
    // A subnormal φ is stored in A as sin φ · ωᵢ with an absolute rounding of 4.9e-324.
    const double rel = phi == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, phi, exact_unit(1, 2, 3), rel, rel);
    EXPECT_NEAR(r.gibbs->dot(exact_unit(1, 2, 3)), 0.5 * phi, tol_for(0.5 * phi, rel)) << "tan(φ/2) = φ/2";
  }
}

// ---- Gibbs vectors: b = s·u, φ = 2 atan(s). ------------------------------------------------------

TEST(Range, GibbsVectorOfEveryMagnitude) {
  const Eigen::Vector3d u = exact_unit(1, 2, 3);
  for (const double s : kScales) {
    const RotationAnalysis r = analyze_spec(GibbsSpec{s * u});
    const double phi = static_cast<double>(2.0L * std::atan(static_cast<ld>(s)));
    if (s >= 1e200) {
      // π − φ = 2/s is far below the rounding of A's entries: a half turn within rounding, about u.
      ASSERT_TRUE(r.axis_sign_ambiguous && *r.axis_sign_ambiguous);
      EXPECT_EQ(*r.angle_rad, std::numbers::pi);
      EXPECT_TRUE(IsNear(*r.axis, u, 1e-15));
      EXPECT_FALSE(r.gibbs);
      continue;
    }
    const double rel = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, phi, u, rel, rel);
  }
}

// ---- Quaternions: any length, any angle. ---------------------------------------------------------

TEST(Range, QuaternionOfEveryLength) {
  for (const double s : kScales) {
    const RotationAnalysis r = analyze_spec(QuaternionSpec{0.5 * s, 0.1 * s, 0.2 * s, 0.3 * s});
    const ld phi = 2.0L * std::atan2(std::sqrt(0.14L), 0.5L);
    const double tol = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, static_cast<double>(phi), exact_unit(1, 2, 3), tol, tol);
  }
  // Components near DBL_MAX: the length 2.6e308 is not a double.
  const RotationAnalysis big = analyze_spec(QuaternionSpec{1.5e308, 1.5e308, 1.5e308, 1.5e308});
  expect_rotation(big, static_cast<double>(2.0L * std::atan2(std::sqrt(3.0L), 1.0L)), exact_unit(1, 1, 1), 1e-15, 1e-15);
}

TEST(Range, QuaternionOfATinyAngle) {
  for (const double s : {1e-300, 1e-200, kSubnormal}) {
    const RotationAnalysis r = analyze_spec(QuaternionSpec{1.0, s, 2 * s, 3 * s});
    const double phi = static_cast<double>(2.0L * static_cast<ld>(s) * std::sqrt(14.0L));
    const double tol = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, phi, exact_unit(1, 2, 3), tol, tol);
  }
}

// ---- Rotation vectors: tiny ones (angles beyond ±10⁶° are refused at the command line). --------

TEST(Range, RotationVectorOfEveryMagnitudeUpToOne) {
  for (const double s : {1e-300, 1e-200, 0.5, kSubnormal}) {  // |r| = 0.5·√14 < π: no wrap
    const RotationAnalysis r = analyze_spec(RotvecSpec{s * Eigen::Vector3d(1, 2, 3)});
    const double phi = static_cast<double>(static_cast<ld>(s) * std::sqrt(14.0L));
    const double tol = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, phi, exact_unit(1, 2, 3), tol, tol);
  }
}

// ---- Euler angles: tiny angles give the rotation vector (a, b, c) to first order, exactly. -------

TEST(Range, EulerAnglesTiny) {
  for (const double s : {1e-300, 1e-200, kSubnormal}) {
    const RotationAnalysis r = analyze_spec(EulerSpec{"XYZ", {s, 2 * s, 3 * s}});
    const double phi = static_cast<double>(static_cast<ld>(s) * std::sqrt(14.0L));
    const double tol = s == kSubnormal ? 1e-12 : 1e-15;
    expect_rotation(r, phi, exact_unit(1, 2, 3), tol, tol);
  }
}

// ---- Matrices: a rotation near I given entry by entry; any A scaled (eigenvalues scale). ---------

TEST(Range, MatrixOfATinyRotation) {
  for (const double t : {1e-300, 1e-200, 1e-100, kSubnormal}) {
    Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
    a(0, 1) = -t;
    a(1, 0) = t;  // 1 − cos t = t²/2 is below the rounding of 1
    const RotationAnalysis r = analyze(a);
    expect_rotation(r, t, Eigen::Vector3d::UnitZ(), 1e-15, 1e-15);
  }
}

TEST(Range, ScaledMatrixKeepsItsEigenvalues) {
  const Eigen::Matrix3d rot = reference_rotation(exact_unit(1, 2, 3), 50 * kDeg);
  for (const double s : kScales) {
    if (s == 1.0) continue;
    const RotationAnalysis r = analyze(s * rot);
    ASSERT_EQ(r.classification, Classification::not_orthogonal);
    ASSERT_TRUE(r.eigenvalues);
    const double tol = s == kSubnormal ? 1e-12 : 1e-14;
    const std::complex<double> expected[] = {{1.0, 0.0}, std::polar(1.0, 50 * kDeg), std::polar(1.0, -50 * kDeg)};
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(std::abs((*r.eigenvalues)[static_cast<std::size_t>(k)] / s - expected[k]), tol) << s << " λ" << k + 1;
    }
  }
}

// ---- Points: a point of any size is off the axis when its direction is. -------------------------

TEST(Range, PointOfEveryMagnitude) {
  const Eigen::Vector3d w = exact_unit(0.3L, 0.5L, 0.81L);
  const Eigen::Matrix3d a = reference_rotation(w, 100 * kDeg);
  for (const double s : kScales) {
    const Eigen::Vector3d v0 = s * Eigen::Vector3d(1, -3, 2);
    const RotationAnalysis r = analyze(a, v0);
    ASSERT_TRUE(r.rhombus);
    ASSERT_TRUE(r.rhombus->angle_rad) << s << ": " << r.rhombus->angle_undefined_reason;
    const double tol = s == kSubnormal ? 1e-11 : 1e-14;
    EXPECT_NEAR(*r.rhombus->angle_rad, 100 * kDeg, tol) << s;
    EXPECT_TRUE(IsNear(r.rhombus->v1 / s, a * Eigen::Vector3d(1, -3, 2), tol)) << s;
  }
  // And a point on the axis at every size is on it.
  for (const double s : kScales) {
    const RotationAnalysis r = analyze(a, Eigen::Vector3d(s * w));
    EXPECT_FALSE(r.rhombus->angle_rad) << s;
  }
}

// ---- The examples of issue 12, each as quoted. ---------------------------------------------------

TEST(Issue12, AxisNearDblMaxIsFiftyDegreesAboutTheDiagonal) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d::Constant(1.5e308), 50 * kDeg});
  expect_rotation(r, 50 * kDeg, exact_unit(1, 1, 1), 1e-15, 1e-15);
}

TEST(Issue12, GibbsNearDblMaxIsAHalfTurnAboutTheDiagonal) {
  const RotationAnalysis r = analyze_spec(GibbsSpec{Eigen::Vector3d::Constant(1.5e308)});
  ASSERT_TRUE(*r.axis_sign_ambiguous);
  EXPECT_EQ(*r.angle_rad, std::numbers::pi);
  EXPECT_TRUE(IsNear(*r.axis, exact_unit(1, 1, 1), 1e-15));
}

TEST(Issue12, SubnormalAxisIsARotation) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d(1e-320, 1e-320, 0), 50 * kDeg});
  expect_rotation(r, 50 * kDeg, exact_unit(1, 1, 0), 1e-15, 1e-15);
}

TEST(Issue12, AngleOf1em200RadHasItsAngleAndGibbsVector) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d::UnitZ(), 1e-200});
  EXPECT_NEAR(*r.angle_rad, 1e-200, 1e-215);
  EXPECT_NEAR(r.gibbs->z(), 5e-201, 5e-216);
  const RotationAnalysis r160 = analyze_spec(AxisAngleSpec{Eigen::Vector3d::UnitZ(), 1e-160});
  EXPECT_NEAR(*r160.angle_rad, 1e-160, 1e-175);  // was 5.6e-6 relative
}

TEST(Issue12, TinyGibbsVectorHasItsAngle) {
  const RotationAnalysis r = analyze_spec(GibbsSpec{Eigen::Vector3d(1e-300, 2e-300, 3e-300)});
  const double phi = static_cast<double>(2.0L * 1e-300L * std::sqrt(14.0L));
  EXPECT_NEAR(*r.angle_rad, phi, 1e-15 * phi);
}

TEST(Issue12, TinyPointIsNotOnTheAxis) {
  const RotationAnalysis r = analyze(reference_rotation(exact_unit(0.3L, 0.5L, 0.81L), 100 * kDeg), Eigen::Vector3d(1e-200, -3e-200, 2e-200));
  EXPECT_TRUE(r.rhombus->angle_rad);
}

TEST(Issue12, TinyAngleAboutMinusZKeepsItsAxisAndEq15) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d(0, 0, -1), 1e-12});
  ASSERT_TRUE(r.axis);
  EXPECT_TRUE(IsNear(*r.axis, Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_LE(r.checks.find("eq15")->residual, 1e-15);  // was 2e-12 with c₂, c₃ of the null axis
  EXPECT_LE(r.checks.find("eq16")->residual, 1e-15);
}

TEST(Issue12, NearHalfTurnAboutMinusZKeepsItsSign) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d(0, 0, -1), 3.141592653589693});
  ASSERT_FALSE(*r.axis_sign_ambiguous);
  EXPECT_TRUE(IsNear(*r.axis, Eigen::Vector3d(0, 0, -1), 1e-15));
  EXPECT_LT(r.quaternion->z, 0.0);
  EXPECT_NEAR(*r.angle_rad, 3.141592653589693, 1e-15);
  // tan(φ/2) = cot((π − φ)/2) with the true π (long double): A's entries ±sin φ carry π − φ to
  // their own rounding, so b keeps it too (the rounded φ alone would lose 1e-3 of it).
  // π − x exactly: kPi − x is exact (Sterbenz), π − kPi = 1.2246467991473531772e-16 (a long double π
  // alone is too coarse: its ulp is 2e-19, 2e-6 of the gap).
  const ld gap = static_cast<ld>(std::numbers::pi - 3.141592653589693) + 1.2246467991473531772e-16L;
  const double t = static_cast<double>(1.0L / std::tan(gap / 2.0L));
  EXPECT_NEAR(-r.gibbs->z() / t, 1.0, 1e-12);
}

TEST(Issue12, HalfTurnSignRuleIsFirstNonZeroComponentPositive) {
  const RotationAnalysis r = analyze_spec(AxisAngleSpec{Eigen::Vector3d(-1e-10, 1, 0), std::numbers::pi});
  ASSERT_TRUE(*r.axis_sign_ambiguous);
  EXPECT_GT(r.axis->x(), 0.0) << "−1e-10 is data, not rounding: it decides the sign";
  EXPECT_TRUE(IsNear(*r.axis, -exact_unit(-1e-10L, 1, 0), 1e-15));
}

// ---- Consistency: the outputs never contradict each other. --------------------------------------

TEST(Consistency, AxisGibbsQuaternionBasisAndProjectionsAgreeAtEveryAngle) {
  auto rng = seeded_rng(1201);
  const double angles[] = {0.0, 1e-300, 1e-200, 1e-16, 1e-12, 1e-6, 0.5, 2.0, std::numbers::pi - 1e-6,
                           std::numbers::pi - 1e-13, std::numbers::pi - 1e-15, std::numbers::pi};
  for (const double phi : angles) {
    for (int n = 0; n < 50; ++n) {
      const Eigen::Vector3d w = random_unit_vector(rng);
      const RotationAnalysis r = analyze(matrix_from_spec(AxisAngleSpec{w, phi}), random_unit_vector(rng));
      ASSERT_EQ(r.classification, Classification::rotation);
      const Eigen::Vector3d qv(r.quaternion->x, r.quaternion->y, r.quaternion->z);
      if (!r.axis) {
        // No axis only at φ = 0 within its uncertainty, and then nothing else claims one.
        EXPECT_LE(phi, *r.angle_uncertainty_rad) << phi;
        EXPECT_EQ(*r.angle_rad, 0.0);
        EXPECT_TRUE(r.gibbs->isZero(0.0));
        EXPECT_TRUE(qv.isZero(0.0));
        continue;
      }
      const Eigen::Vector3d& a = *r.axis;
      EXPECT_NEAR(a.norm(), 1.0, 1e-15);
      EXPECT_GE(r.quaternion->w, 0.0);
      EXPECT_TRUE(IsNear(direction(qv), a, 1e-15)) << phi;
      if (r.gibbs && !r.gibbs->isZero(0.0)) {
        EXPECT_TRUE(IsNear(direction(*r.gibbs), a, 1e-15)) << phi;
      }
      EXPECT_EQ(r.gibbs.has_value(), !*r.axis_sign_ambiguous);
      EXPECT_TRUE(IsNear(r.c2->cross(*r.c3), a, 1e-15)) << phi;
      if (r.rhombus->v0_star) {  // NOLINT
        EXPECT_LE(std::abs(a.dot(*r.rhombus->v0_star)) + std::abs(a.dot(*r.rhombus->v1_star)), 1e-15);
      }
      // Not the generating ω up to sign: the sign is read wherever it can be.
      if (!*r.axis_sign_ambiguous) {
        EXPECT_TRUE(IsNear(a, w, 1e-14)) << phi;
      }
    }
  }
}

}  // namespace
}  // namespace rotviz::core
