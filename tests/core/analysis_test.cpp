// SPDX-License-Identifier: MIT
#include "rotviz/core/analysis.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;

/// Every check present must be below tol; names are unique.
void expect_checks_below(const RotationAnalysis& r, double tol) {
  std::set<std::string> names;
  for (const Check& c : r.checks) {
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate check " << c.name;
    EXPECT_LE(c.residual, tol) << c.name;
  }
}

void expect_rotation_fields(const RotationAnalysis& r, bool with_axis, bool with_gibbs) {
  ASSERT_EQ(r.classification, Classification::rotation);
  EXPECT_EQ(r.not_rotation_reason, nullptr);
  ASSERT_TRUE(r.angle_rad && r.axis_sign_ambiguous && r.eigenvalues && r.c2 && r.c3 && r.quaternion);
  EXPECT_EQ(r.axis.has_value(), with_axis);
  EXPECT_EQ(r.gibbs.has_value(), with_gibbs);
  EXPECT_EQ(r.cayley_matrix.has_value(), with_gibbs);
  EXPECT_EQ(r.gibbs_undefined_reason == nullptr, with_gibbs);
}

/// A non-rotation keeps what every matrix has (eigenvalues, v₁ = A v₀, d⁺, d⁻) and nothing else.
void expect_rotation_fields_empty(const RotationAnalysis& r, const std::optional<Eigen::Vector3d>& v0) {
  EXPECT_NE(r.classification, Classification::rotation);
  EXPECT_FALSE(r.angle_rad || r.axis || r.axis_sign_ambiguous || r.gibbs || r.cayley_matrix ||
               r.cayley_matrix_eq1 || r.c2 || r.c3 || r.quaternion);
  ASSERT_NE(r.not_rotation_reason, nullptr);
  ASSERT_NE(r.gibbs_undefined_reason, nullptr);
  EXPECT_TRUE(r.checks.find("orthogonality") && r.checks.find("det") && r.checks.find("char_poly_at_eigenvalues"));
  ASSERT_TRUE(r.eigenvalues);
  const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(r.matrix);
  for (const std::complex<double>& l : *r.eigenvalues) {
    EXPECT_LT((solver.eigenvalues().array() - l).abs().minCoeff(), 1e-12);
  }
  EXPECT_EQ(r.rhombus.has_value(), v0.has_value());
  if (v0) {
    EXPECT_TRUE(IsNear(r.rhombus->v1, r.matrix * *v0, 1e-15));
    EXPECT_TRUE(IsNear(r.rhombus->d_plus, r.matrix * *v0 + *v0, 1e-15));
    EXPECT_TRUE(IsNear(r.rhombus->d_minus, r.matrix * *v0 - *v0, 1e-15));
    EXPECT_FALSE(r.rhombus->angle_rad);
    // Issue 24: a det −1 matrix with an axis has its invariant plane D and the projections onto it.
    const bool plane = r.improper && r.improper->axis;
    EXPECT_EQ(r.rhombus->v0_star.has_value(), plane);
    if (plane) EXPECT_NEAR(r.improper->axis->dot(*r.rhombus->v0_star), 0.0, 1e-14 * v0->norm());
  }
}

TEST(Analysis, SeededRandomRotationsPassEveryCheckAndAgreeWithEigen) {
  auto rng = seeded_rng(80);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const Eigen::Vector3d v0 = 1.5 * random_unit_vector(rng);
    const RotationAnalysis r = analyze(a, v0);
    expect_rotation_fields(r, true, true);
    ASSERT_TRUE(r.rhombus);
    EXPECT_EQ(r.checks.size(), 22u);
    // Residuals scale with |b|² (inverse of I − B) for rotations near π; random ones rarely are.
    expect_checks_below(r, 1e-12 * (1.0 + r.gibbs->squaredNorm()));
    // Independent routes.
    const Eigen::AngleAxisd ref(a);
    EXPECT_NEAR(*r.angle_rad, ref.angle(), 1e-13);
    EXPECT_TRUE(IsNear(*r.axis, ref.axis(), 1e-10));
    const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
    for (const std::complex<double>& l : *r.eigenvalues) {
      EXPECT_LT((solver.eigenvalues().array() - l).abs().minCoeff(), 1e-12);
    }
    const Eigen::Quaterniond q(a);
    const double sign = q.w() < 0 ? -1.0 : 1.0;
    EXPECT_TRUE(IsNear(Eigen::Vector4d(r.quaternion->w, r.quaternion->x, r.quaternion->y, r.quaternion->z),
                       sign * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z()), 1e-12));
    EXPECT_NEAR(*r.rhombus->angle_rad, *r.angle_rad, 1e-12);
  }
}

TEST(Analysis, Identity) {
  const RotationAnalysis r = analyze(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0));
  expect_rotation_fields(r, false, true);
  EXPECT_EQ(*r.angle_rad, 0.0);
  EXPECT_TRUE(IsNear(*r.gibbs, Eigen::Vector3d::Zero(), 0.0));
  EXPECT_FALSE(r.rhombus->angle_rad);
  expect_checks_below(r, 0.0);
}

TEST(Analysis, TinyAngle) {
  auto rng = seeded_rng(81);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const RotationAnalysis r = analyze(reference_rotation(w, 1e-9), random_unit_vector(rng));
    expect_rotation_fields(r, true, true);
    EXPECT_NEAR(*r.angle_rad, 1e-9, 1e-15);
    EXPECT_TRUE(IsNear(*r.gibbs, 0.5e-9 * w, 1e-16));
    expect_checks_below(r, 1e-14);
  }
}

TEST(Analysis, HalfTurnHasNoGibbsVector) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    for (const Eigen::Matrix3d& a : {exact_half_turn(w), reference_rotation(w, kPi)}) {
      const RotationAnalysis r = analyze(a, Eigen::Vector3d(0.3, 0.2, -0.9));
      ASSERT_TRUE(r.axis_sign_ambiguous && *r.axis_sign_ambiguous) << "must take the half-turn branch";
      ASSERT_FALSE(r.gibbs);
      expect_rotation_fields(r, true, false);
      EXPECT_EQ(std::string(r.gibbs_undefined_reason).rfind("φ = π", 0), 0u);
      EXPECT_TRUE(IsNear(*r.axis, canonical(w), 1e-15));
      EXPECT_FALSE(r.checks.find("cayley_eq4"));
      EXPECT_FALSE(r.checks.find("d_minus_eq_B_d_plus"));
      expect_checks_below(r, 1e-14);
    }
  }
}

TEST(Analysis, NearHalfTurnHasAHugeGibbsVector) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const RotationAnalysis r = analyze(reference_rotation(w, kPi - 1e-9), Eigen::Vector3d(0.3, 0.2, -0.9));
    ASSERT_FALSE(*r.axis_sign_ambiguous) << "π − 1e-9 is not a half turn";
    ASSERT_TRUE(r.gibbs);
    expect_rotation_fields(r, true, true);
    EXPECT_NEAR(r.gibbs->norm() / (2.0 / 1e-9), 1.0, 1e-6);  // tan(φ/2) ≈ 2/(π − φ)
    // Checks through (I − B)⁻¹ and b × d⁺ carry |b| ≈ 2e9 times the rounding of A; the rest
    // stay at rounding level.
    for (const Check& c : r.checks) {
      const std::string name = c.name;
      const bool through_b = name.rfind("cayley", 0) == 0 || name == "rodrigues_vs_cayley" ||
                             name == "d_minus_eq_B_d_plus";
      EXPECT_LE(c.residual, through_b ? 1e-5 : 1e-14) << name;
    }
  }
}

TEST(Analysis, ReflectionHasOnlyTheCommonFields) {
  auto rng = seeded_rng(82);
  for (int n = 0; n < 200; ++n) {
    const RotationAnalysis r = analyze(-random_rotation(rng), Eigen::Vector3d(1, 2, 3));
    ASSERT_EQ(r.classification, Classification::reflection);
    expect_rotation_fields_empty(r, Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(r.checks.size(), 4u);
    ASSERT_TRUE(r.improper);
    EXPECT_LE(r.checks.find("improper_form")->residual, 1e-14);
    EXPECT_EQ(std::string(r.not_rotation_reason), "not a rotation: det = -1 (improper: a plane reflection, a rotoreflection or -I)");
    EXPECT_EQ(std::string(r.gibbs_undefined_reason).rfind("det = -1", 0), 0u);
    EXPECT_NEAR(r.determinant, -1.0, 1e-14);
  }
}

TEST(Analysis, Noise1e6IsNotOrthogonalUnlessTheToleranceIsRaised) {
  auto rng = seeded_rng(83);
  for (int n = 0; n < 200; ++n) {
    const Eigen::Matrix3d a = with_noise(random_rotation(rng), 1e-6, rng);
    const RotationAnalysis r = analyze(a);
    if (r.orthogonality_residual <= 1e-6) continue;
    ASSERT_EQ(r.classification, Classification::not_orthogonal);
    expect_rotation_fields_empty(r, std::nullopt);
    EXPECT_EQ(r.checks.size(), 3u);
    EXPECT_EQ(std::string(r.not_rotation_reason).rfind("not a rotation: ", 0), 0u);
    const RotationAnalysis raised = analyze(a, std::nullopt, OrthogonalityTolerance{1e-4, 1e-4});
    expect_rotation_fields(raised, true, true);
    EXPECT_LE(raised.checks.find("rodrigues")->residual, 1e-5);
  }
}

TEST(Analysis, Noise1e12IsStillARotationWithSmallResiduals) {
  auto rng = seeded_rng(84);
  for (int n = 0; n < 500; ++n) {
    const RotationAnalysis r = analyze(with_noise(random_rotation(rng), 1e-12, rng));
    ASSERT_EQ(r.classification, Classification::rotation);
    expect_checks_below(r, 1e-10 * (1.0 + r.gibbs->squaredNorm()));
  }
}

TEST(Analysis, NonFiniteMatrixIsNotOrthogonal) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  a(0, 1) = std::nan("");
  const RotationAnalysis r = analyze(a);
  ASSERT_EQ(r.classification, Classification::not_orthogonal);
  EXPECT_FALSE(r.angle_rad || r.axis || r.gibbs || r.eigenvalues || r.quaternion || r.rhombus);
  EXPECT_EQ(r.checks.size(), 2u);
}

}  // namespace
}  // namespace rotviz::core
