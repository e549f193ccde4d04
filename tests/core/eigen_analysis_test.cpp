// SPDX-License-Identifier: MIT
#include "rotviz/core/eigen_analysis.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>

#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;
using cd = std::complex<double>;

Eigen::Matrix3d random_matrix(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = u(rng);
  return a;
}

/// Checks A c₂ = c₂ cosφ + c₃ sinφ (eq. 15), A c₃ = −c₂ sinφ + c₃ cosφ (eq. 16), orthonormality
/// and c₂ × c₃ = ω.
void expect_basis(const Eigen::Matrix3d& a, const Eigen::Vector3d& w, double phi, const InPlaneBasis& b,
                  double tol) {
  EXPECT_NEAR(b.c2.norm(), 1.0, tol);
  EXPECT_NEAR(b.c3.norm(), 1.0, tol);
  EXPECT_NEAR(b.c2.dot(b.c3), 0.0, tol);
  EXPECT_TRUE(IsNear(b.c2.cross(b.c3), w, tol));
  EXPECT_TRUE(IsNear(a * b.c2, b.c2 * std::cos(phi) + b.c3 * std::sin(phi), tol));
  EXPECT_TRUE(IsNear(a * b.c3, -b.c2 * std::sin(phi) + b.c3 * std::cos(phi), tol));
}

TEST(EigenAnalysis, Eq7IsTheCharacteristicPolynomialOfAnyMatrix) {
  auto rng = seeded_rng(30);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_matrix(rng);
    const CharacteristicPolynomial p = characteristic_polynomial(a);
    EXPECT_EQ(p.c3, -1.0);
    for (const double l : {-1.5, 0.0, 0.7, 2.0}) {
      const double det = (a - l * Eigen::Matrix3d::Identity()).determinant();
      EXPECT_NEAR(p(l).real(), det, 1e-12);
    }
    // Its roots are the eigen solver's eigenvalues.
    const Eigen::EigenSolver<Eigen::Matrix3d> solver(a);
    for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(p(solver.eigenvalues()(k))), 1e-11);
  }
}

TEST(EigenAnalysis, CofactorIsAOnSO3AndMinusAOnReflections) {
  auto rng = seeded_rng(31);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d r = random_rotation(rng);
    EXPECT_TRUE(IsNear(cofactor_matrix(r), r, 4e-15));
    EXPECT_TRUE(IsNear(cofactor_matrix(-r), r, 4e-15));  // cof(−R) = −(−R)
    const Eigen::Matrix3d a = random_matrix(rng);
    // General 3×3: cof(A) = det(A) A⁻ᵀ (cofactor definition, checked against Eigen's inverse).
    if (std::abs(a.determinant()) > 0.1) {
      EXPECT_TRUE(IsNear(cofactor_matrix(a), a.determinant() * a.inverse().transpose(), 1e-12));
    }
  }
}

TEST(EigenAnalysis, Eq8And10FactorEq7OnSO3) {
  auto rng = seeded_rng(32);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 0.0, kPi);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const CharacteristicPolynomial p = characteristic_polynomial(a);
    const double tr = a.trace();
    const double cos_phi = (tr - 1.0) / 2.0;  // eq. (9)
    EXPECT_NEAR(cos_phi, std::cos(phi), 1e-15);
    for (const cd l : {cd(0.3), cd(-2.0), cd(0.0, 1.0), cd(1.5, -0.5)}) {
      const cd eq8 = -(l - 1.0) * (l * l - l * (tr - 1.0) + 1.0);
      const cd eq10 = -(l - 1.0) * (l * l - 2.0 * cos_phi * l + 1.0);
      EXPECT_LT(std::abs(p(l) - eq8), 1e-13);
      EXPECT_LT(std::abs(p(l) - eq10), 1e-13);
    }
  }
}

TEST(EigenAnalysis, ClosedFormEigenvaluesMatchComplexEigenSolver) {
  auto rng = seeded_rng(33);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 1e-3, kPi - 1e-3);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const auto lambda = rotation_eigenvalues(phi);
    EXPECT_EQ(lambda[0], cd(1.0));
    EXPECT_NEAR(lambda[1].imag(), std::sin(phi), 1e-15);  // λ₂ = e^{+jφ}
    const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
    for (const cd& l : lambda) {
      double best = 1e9;
      for (int k = 0; k < 3; ++k) best = std::min(best, std::abs(solver.eigenvalues()(k) - l));
      EXPECT_LT(best, 1e-13);
    }
  }
}

TEST(EigenAnalysis, AxisIsTheEigenvectorOfEigenvalueOne) {
  auto rng = seeded_rng(34);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Matrix3d a = random_rotation(rng);
    const AxisAngle aa = axis_angle_from_rotation(a);
    ASSERT_TRUE(aa.axis);
    const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
    Eigen::Index k = 0;
    (solver.eigenvalues().array() - cd(1.0)).abs().minCoeff(&k);
    Eigen::Vector3d e1 = solver.eigenvectors().col(k).real();
    // e1 has arbitrary (complex) scale; fix its phase through its largest component.
    Eigen::Index m = 0;
    solver.eigenvectors().col(k).cwiseAbs().maxCoeff(&m);
    const cd phase = solver.eigenvectors()(m, k) / std::abs(solver.eigenvectors()(m, k));
    e1 = (solver.eigenvectors().col(k) / phase).real().normalized();
    if (e1.dot(*aa.axis) < 0) e1 = -e1;
    EXPECT_TRUE(IsNear(e1, *aa.axis, 1e-10));
  }
}

TEST(EigenAnalysis, ClosedFormBasisSatisfiesEq15And16InAllRegimes) {
  auto rng = seeded_rng(35);
  // Seeded random.
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 0.0, kPi);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const AxisAngle aa = axis_angle_from_rotation(a);
    ASSERT_TRUE(aa.axis);
    expect_basis(a, *aa.axis, aa.angle_rad, in_plane_basis(aa), 1e-13);
  }
  // Identity: no axis, c₂ = x, c₃ = y by convention.
  const InPlaneBasis id = in_plane_basis(axis_angle_from_rotation(Eigen::Matrix3d::Identity()));
  EXPECT_TRUE(IsNear(id.c2, Eigen::Vector3d::UnitX(), 0.0));
  EXPECT_TRUE(IsNear(id.c3, Eigen::Vector3d::UnitY(), 0.0));
  // Tiny angles, half turns and near half turns about the hard axes.
  for (const Eigen::Vector3d& w : hard_axes()) {
    for (const double phi : {1e-9, kPi - 1e-9, kPi}) {
      const Eigen::Matrix3d a = reference_rotation(w, phi);
      const AxisAngle aa = axis_angle_from_rotation(a);
      ASSERT_TRUE(aa.axis);
      expect_basis(a, *aa.axis, aa.angle_rad, in_plane_basis(aa), 1e-14);
    }
  }
}

TEST(EigenAnalysis, EigenSolverRouteAgreesWithClosedForm) {
  auto rng = seeded_rng(36);
  for (int n = 0; n < kRandomCases; ++n) {
    const Eigen::Vector3d w = random_unit_vector(rng);
    const double phi = random_angle(rng, 1e-3, kPi - 1e-3);
    const Eigen::Matrix3d a = reference_rotation(w, phi);
    const auto by_solver = in_plane_basis_by_eigen_solver(a);
    ASSERT_TRUE(by_solver);
    // Independent of axis_angle: c₂ × c₃ must come out as the generating ω.
    expect_basis(a, w, phi, *by_solver, 1e-10);
    // Same plane, same orientation as the closed form (the two differ by a turn within D).
    const InPlaneBasis closed = in_plane_basis(axis_angle_from_rotation(a));
    EXPECT_NEAR(by_solver->c2.dot(w), 0.0, 1e-10);
    EXPECT_TRUE(IsNear(by_solver->c2.cross(by_solver->c3), closed.c2.cross(closed.c3), 1e-10));
  }
}

TEST(EigenAnalysis, EigenSolverRouteHasNoBasisWhereEq13And14Break) {
  ASSERT_FALSE(in_plane_basis_by_eigen_solver(Eigen::Matrix3d::Identity()));
  for (const Eigen::Vector3d& w : hard_axes()) {
    EXPECT_FALSE(in_plane_basis_by_eigen_solver(exact_half_turn(w))) << w.transpose();
  }
}

}  // namespace
}  // namespace rotviz::core
