// SPDX-License-Identifier: MIT
/// tests/core/equations_test.cpp — every numbered equation (1)–(20) of the notes, in its
/// corrected form (docs/errata.md), on seeded random rotations. One test per equation or pair.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <cmath>
#include <complex>
#include <random>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/eigen_analysis.hpp"
#include "rotviz/core/rhombus.hpp"
#include "rotviz/core/spec.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;
using cd = std::complex<double>;

const Eigen::Matrix3d kI = Eigen::Matrix3d::Identity();
constexpr int kCases = 500;

struct Case {
  Eigen::Vector3d w;
  double phi;
  Eigen::Matrix3d a;
};

/// φ away from 0 and π so that every equation (including (13)–(14)) is defined.
Case random_case(std::mt19937_64& rng) {
  const Eigen::Vector3d w = random_unit_vector(rng);
  const double phi = random_angle(rng, 0.05, kPi - 0.05);
  return {w, phi, reference_rotation(w, phi)};
}

TEST(Equations, Eq01_DMinusIsBDPlus) {
  auto rng = seeded_rng(100);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Matrix3d b = (c.a - kI) * (c.a + kI).inverse();
    const Eigen::Vector3d v0 = random_unit_vector(rng);
    EXPECT_TRUE(IsNear((c.a - kI) * v0, b * ((c.a + kI) * v0), 1e-12));
    EXPECT_TRUE(IsNear(*cayley_from_orthogonal(c.a).matrix, b, 1e-11));
  }
}

TEST(Equations, Eq02And03_QuadraticFormVanishesSoBIsSkew) {
  auto rng = seeded_rng(101);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Matrix3d b = *cayley_from_orthogonal(c.a).matrix;
    const Eigen::Vector3d y = random_unit_vector(rng);
    double sums = 0.0;  // eq. (2), corrected: j = i+1..3
    for (int i = 0; i < 3; ++i) sums += b(i, i) * y(i) * y(i);
    for (int i = 0; i < 3; ++i) {
      for (int j = i + 1; j < 3; ++j) sums += (b(i, j) + b(j, i)) * y(i) * y(j);
    }
    EXPECT_NEAR(y.dot(b * y), sums, 1e-12);
    EXPECT_NEAR(sums, 0.0, 1e-11);
    EXPECT_TRUE(IsNear(b, -b.transpose(), 1e-11));  // eq. (3)
  }
}

TEST(Equations, Eq04_CayleyFormulaInBothOrders) {
  auto rng = seeded_rng(102);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Matrix3d b = *cayley_from_orthogonal(c.a).matrix;
    EXPECT_TRUE(IsNear(rotation_from_cayley_eq4(b), c.a, 1e-10));
    EXPECT_TRUE(IsNear(rotation_from_cayley_other_order(b), c.a, 1e-10));
    // (I + B) and (I − B)⁻¹ commute.
    const Eigen::Matrix3d p = kI + b;
    const Eigen::Matrix3d q = (kI - b).inverse();
    EXPECT_TRUE(IsNear(p * q, q * p, 1e-10));
  }
}

TEST(Equations, Eq05_SymbolicEntriesAreRowMajor) {
  // a_ij is row i, column j; a MatrixSpec lists a₁₁ a₁₂ a₁₃ a₂₁ …
  const Eigen::Matrix3d a = matrix_from_spec(MatrixSpec{{11, 12, 13, 21, 22, 23, 31, 32, 33}});
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_EQ(a(i, j), 10.0 * (i + 1) + (j + 1));
  }
}

TEST(Equations, Eq06To08_CharacteristicPolynomial) {
  auto rng = seeded_rng(103);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const CharacteristicPolynomial p = characteristic_polynomial(c.a);
    const double tr = c.a.trace();
    for (const double l : {-2.0, -0.3, 0.5, 1.7}) {
      const double eq6 = (c.a - l * kI).determinant();
      EXPECT_NEAR(p(l).real(), eq6, 1e-13);                                     // eq. (7)
      EXPECT_NEAR(eq6, -(l - 1.0) * (l * l - l * (tr - 1.0) + 1.0), 1e-13);     // eq. (8)
    }
    EXPECT_TRUE(IsNear(cofactor_matrix(c.a), c.a, 1e-14));  // cof(a_ij) = a_ij on SO(3)
    EXPECT_NEAR(p.c0, 1.0, 1e-14);                           // det A = 1
  }
}

TEST(Equations, Eq09And10_CosineOfTheAngle) {
  auto rng = seeded_rng(104);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const double cos_phi = (c.a.trace() - 1.0) / 2.0;
    EXPECT_NEAR(cos_phi, std::cos(c.phi), 1e-15);
    const CharacteristicPolynomial p = characteristic_polynomial(c.a);
    for (const cd l : {cd(0.4, 0.3), cd(-1.2)}) {
      EXPECT_LT(std::abs(p(l) + (l - 1.0) * (l * l - 2.0 * cos_phi * l + 1.0)), 1e-13);
    }
  }
}

TEST(Equations, Eq11And12_Eigenvalues) {
  auto rng = seeded_rng(105);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(c.a);
    const auto lambda = rotation_eigenvalues(c.phi);
    EXPECT_EQ(lambda[1], std::conj(lambda[2]));
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT((solver.eigenvalues().array() - lambda[static_cast<std::size_t>(k)]).abs().minCoeff(), 1e-13);
      // A e_j = λ_j e_j for the solver's eigenvectors.
      const Eigen::Vector3cd e = solver.eigenvectors().col(k);
      EXPECT_TRUE(IsNear(c.a.cast<cd>() * e, solver.eigenvalues()(k) * e, 1e-13));
    }
  }
}

TEST(Equations, Eq13To16_RealBasisOfThePlane) {
  auto rng = seeded_rng(106);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(c.a);
    Eigen::Index k = 0;
    solver.eigenvalues().imag().maxCoeff(&k);
    const Eigen::Vector3cd e2 = solver.eigenvectors().col(k);
    const ComplexPair p = c2_c3_from_eigenvectors_eq13_14(e2, e2.conjugate());  // eqs. (13)–(14)
    ASSERT_LT(p.c2.imag().norm() + p.c3.imag().norm(), 1e-15);
    const Eigen::Vector3d c2 = p.c2.real();
    const Eigen::Vector3d c3 = p.c3.real();
    EXPECT_NEAR(c2.dot(c3), 0.0, 1e-14);
    EXPECT_NEAR(c2.dot(c.w), 0.0, 1e-13);
    EXPECT_NEAR(c3.dot(c.w), 0.0, 1e-13);
    EXPECT_TRUE(IsNear(c.a * c2, c2 * std::cos(c.phi) + c3 * std::sin(c.phi), 1e-13));   // eq. (15)
    EXPECT_TRUE(IsNear(c.a * c3, -c2 * std::sin(c.phi) + c3 * std::cos(c.phi), 1e-13));  // eq. (16)
  }
}

TEST(Equations, Eq17_HatIsTheCrossProduct) {
  auto rng = seeded_rng(107);
  for (int n = 0; n < kCases; ++n) {
    const Eigen::Vector3d b = random_unit_vector(rng);
    const Eigen::Vector3d v = random_unit_vector(rng);
    EXPECT_TRUE(IsNear(hat(b) * v, b.cross(v), 1e-16));
  }
}

TEST(Equations, Eq18_BKillsTheAxis) {
  auto rng = seeded_rng(108);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Matrix3d b = *cayley_from_orthogonal(c.a).matrix;
    EXPECT_TRUE(IsNear((rotation_from_cayley_eq4(b) - kI) * c.w, Eigen::Vector3d::Zero(), 1e-10));
    EXPECT_TRUE(IsNear(2.0 * b * c.w, Eigen::Vector3d::Zero(), 1e-10));  // (I − B)·(18)
    EXPECT_NEAR(std::abs(vee(b).normalized().dot(c.w)), 1.0, 1e-12);     // b ∥ e₁
  }
}

TEST(Equations, Eq19_ProjectedRhombusAndTheTanHalfAngle) {
  auto rng = seeded_rng(109);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Vector3d b = vee(*cayley_from_orthogonal(c.a).matrix);
    const Rhombus r = rhombus_for_point(c.a, 2.0 * random_unit_vector(rng));
    ASSERT_TRUE(r.angle_rad);
    const Eigen::Vector3d diff = *r.v1_star - *r.v0_star;
    const Eigen::Vector3d sum = *r.v1_star + *r.v0_star;
    EXPECT_TRUE(IsNear(diff, b.cross(sum), 1e-10));       // eq. (19), corrected
    EXPECT_NEAR(b.dot(sum), 0.0, 1e-10);                  // b ⟂ (v₁* + v₀*)
    EXPECT_NEAR(b.norm(), diff.norm() / sum.norm(), 1e-9 * (1.0 + b.norm()));  // |b| = tan(φ/2)
    EXPECT_NEAR(b.norm(), std::tan(c.phi / 2), 1e-9 * (1.0 + b.norm()));
    EXPECT_TRUE(IsNear(b, std::tan(c.phi / 2) * c.w, 1e-9 * (1.0 + b.norm())));  // b = tan(φ/2) ω
  }
}

TEST(Equations, Eq20_OmegaHatAndRodrigues) {
  auto rng = seeded_rng(110);
  for (int n = 0; n < kCases; ++n) {
    const Case c = random_case(rng);
    const Eigen::Matrix3d w = hat(c.w);  // eq. (20), corrected
    const Eigen::Vector3d v = random_unit_vector(rng);
    EXPECT_TRUE(IsNear(w * v, c.w.cross(v), 1e-16));
    EXPECT_TRUE(IsNear(*cayley_from_orthogonal(c.a).matrix, std::tan(c.phi / 2) * w, 1e-10));  // B = tan(φ/2) ω̂
    const Eigen::Matrix3d t = std::tan(c.phi / 2) * w;
    EXPECT_TRUE(IsNear((kI - t).inverse() * (kI + t), c.a, 1e-10));
    EXPECT_TRUE(IsNear(kI + std::sin(c.phi) * w + (1 - std::cos(c.phi)) * w * w, c.a, 1e-14));  // Rodrigues
  }
}

// §2's "other order" needs neither A orthogonal nor B skew: (I + B) and (I − B)⁻¹ commute for any
// B with I − B invertible (both are functions of B).
TEST(Equations, OtherOrderHoldsForAnyBWithIMinusBInvertible) {
  auto rng = seeded_rng(1214);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const Eigen::Matrix3d i3 = Eigen::Matrix3d::Identity();
  for (int n = 0; n < 200; ++n) {
    Eigen::Matrix3d b;
    for (int k = 0; k < 9; ++k) b(k / 3, k % 3) = u(rng);  // not skew
    if (std::abs((i3 - b).determinant()) < 1e-3) continue;
    const Eigen::Matrix3d inv = (i3 - b).inverse();
    EXPECT_LT((inv * (i3 + b) - (i3 + b) * inv).norm(), 1e-10 * (1.0 + inv.norm() * (i3 + b).norm()));
  }
}

}  // namespace
}  // namespace rotviz::core
