// SPDX-License-Identifier: MIT
/// tests/core/errata_test.cpp — one test per entry of docs/errata.md.
///
/// Each test first evaluates the formula exactly as printed in the notes and asserts that it
/// VIOLATES the identity on a concrete case, then evaluates the corrected formula and asserts
/// that it holds. If the notes were right, the first half of the test would fail.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

#include <cmath>
#include <complex>
#include <limits>
#include <utility>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/eigen_analysis.hpp"
#include "rotviz/core/rhombus.hpp"
#include "rotviz/core/so3.hpp"
#include "tests/core/eigen_matchers.hpp"
#include "tests/core/test_support.hpp"

namespace rotviz::core {
namespace {

using namespace testing_support;
using cd = std::complex<double>;

const Eigen::Matrix3d kI = Eigen::Matrix3d::Identity();

double smallest_singular_value(const Eigen::Matrix3d& m) {
  return Eigen::JacobiSVD<Eigen::Matrix3d>(m).singularValues()(2);
}

/// A fixed, generic rotation for the concrete cases: φ = 1.2 about (2, −1, 2)/3.
const Eigen::Vector3d kAxis = Eigen::Vector3d(2, -1, 2) / 3.0;
constexpr double kPhi = 1.2;
Eigen::Matrix3d generic_rotation() { return reference_rotation(kAxis, kPhi); }

// E1 — eq. (2): the printed matrix has b31 in row 3, column 2, where b32 belongs.
TEST(Errata, E1_Eq2MatrixPrintsB31WhereB32Belongs) {
  const Eigen::Matrix3d b = *cayley_from_orthogonal(generic_rotation()).matrix;  // eq. (1), skew
  const Eigen::Vector3d y(0.3, -0.8, 1.1);
  Eigen::Matrix3d printed = b;
  printed(2, 1) = b(2, 0);  // "b31 b31 b33" in the third row
  const double printed_form = y.dot(printed * y);
  ASSERT_GT(std::abs(b(2, 0) - b(2, 1)), 0.1);  // the case is not degenerate
  EXPECT_GT(std::abs(printed_form), 1e-3) << "printed eq. (2) would give yᵀBy = 0";
  EXPECT_NEAR(y.dot(b * y), 0.0, 1e-15);  // corrected: b32 there, and yᵀBy = 0
}

/// Right-hand side of eq. (2) with the inner sum starting at j = first_j(i).
template <class FirstJ>
double eq2_sums(const Eigen::Matrix3d& b, const Eigen::Vector3d& y, FirstJ first_j) {
  double s = 0.0;
  for (int i = 0; i < 3; ++i) s += b(i, i) * y(i) * y(i);
  for (int i = 0; i < 3; ++i) {
    for (int j = first_j(i); j < 3; ++j) s += (b(i, j) + b(j, i)) * y(i) * y(j);
  }
  return s;
}

// E2 — eq. (2): the double sum runs j = i..3 and counts the diagonal a second (and third) time.
TEST(Errata, E2_Eq2DoubleSumCountsTheDiagonalAgain) {
  // Eq. (2) is the expansion of yᵀBy for a general B (it is used to *derive* skew-symmetry), so
  // the concrete case is a B with a non-zero diagonal.
  Eigen::Matrix3d b;
  b << 1.0, 2.0, -0.5,
       0.3, -1.5, 0.7,
       0.9, 0.4, 2.5;
  const Eigen::Vector3d y(0.3, -0.8, 1.1);
  const double quadratic_form = y.dot(b * y);
  const double printed = eq2_sums(b, y, [](int i) { return i; });        // j = i..3
  const double corrected = eq2_sums(b, y, [](int i) { return i + 1; });  // j = i+1..3
  EXPECT_GT(std::abs(printed - quadratic_form), 1.0);
  EXPECT_NEAR(printed - quadratic_form, 2.0 * (b.diagonal().array() * y.array().square()).sum(), 1e-14);
  EXPECT_NEAR(corrected, quadratic_form, 1e-14);
}

// E3 — §2: "any orthogonal matrix" is a Cayley transform. No orthogonal matrix with det −1 is.
TEST(Errata, E3_Section2CayleyFailsForEveryReflection) {
  auto rng = seeded_rng(90);
  for (int n = 0; n < 500; ++n) {
    // Printed claim, first half: eq. (1) needs (A + I)⁻¹, but every 3×3 orthogonal reflection has
    // eigenvalue −1 (its eigenvalues are −1, e^{±jφ}), so A + I is singular.
    const Eigen::Vector3d u = random_unit_vector(rng);
    const Eigen::Matrix3d reflection = random_rotation(rng) * (kI - 2.0 * u * u.transpose());
    ASSERT_NEAR(reflection.determinant(), -1.0, 1e-14);
    EXPECT_LT(smallest_singular_value(reflection + kI), 1e-14);
    // Second half: eq. (4) only ever produces det +1, since det(I + B) = det((I + B)ᵀ) = det(I − B).
    const Eigen::Matrix3d skew = hat(5.0 * random_unit_vector(rng));
    EXPECT_NEAR(rotation_from_cayley_eq4(skew).determinant(), 1.0, 1e-13);
    // Corrected: core refuses and says why.
    const CayleyResult r = cayley_from_orthogonal(reflection);
    EXPECT_FALSE(r.matrix);
    EXPECT_STREQ(r.why_not, "det = -1: every orthogonal reflection has eigenvalue -1, so A + I is singular");
  }
}

// E4 — §2 again: rotations by φ = π have eigenvalue −1 twice; A + I is singular.
TEST(Errata, E4_Section2CayleyFailsForHalfTurns) {
  for (const Eigen::Vector3d& w : hard_axes()) {
    const Eigen::Matrix3d a = exact_half_turn(w);
    ASSERT_NEAR(a.determinant(), 1.0, 1e-15);  // a rotation, not a reflection
    EXPECT_LT(smallest_singular_value(a + kI), 1e-15);
    EXPECT_FALSE(cayley_from_orthogonal(a).matrix);
    // Corrected statement: every rotation with φ < π has one (here π − 1e-6).
    const Eigen::Matrix3d near = reference_rotation(w, kPi - 1e-6);
    const auto b = cayley_from_orthogonal(near).matrix;
    ASSERT_TRUE(b);
    EXPECT_TRUE(IsNear(rotation_from_cayley_eq4(*b), near, 1e-8));
  }
}

// E5 — §4 "recall v₁ − v₀ = b × (v₁ − v₀)" and eq. (19): the right side must have v₁ + v₀.
TEST(Errata, E5_Section4AndEq19HaveDifferenceWhereSumBelongs) {
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::Vector3d b = std::tan(kPhi / 2) * kAxis;
  const Eigen::Vector3d v0(0.4, 1.3, -0.6);
  const Eigen::Vector3d v1 = a * v0;
  // Unprojected "recall": b × d⁻ is orthogonal to d⁻, so it cannot equal a non-zero d⁻.
  EXPECT_GT((v1 - v0 - b.cross(v1 - v0)).norm(), 0.1);
  EXPECT_TRUE(IsNear(v1 - v0, b.cross(v1 + v0), 1e-15));  // corrected: d⁻ = B d⁺
  // Eq. (19) on the projections onto D.
  const Eigen::Vector3d v0s = v0 - kAxis.dot(v0) * kAxis;
  const Eigen::Vector3d v1s = v1 - kAxis.dot(v1) * kAxis;
  EXPECT_GT((v1s - v0s - b.cross(v1s - v0s)).norm(), 0.1);
  EXPECT_TRUE(IsNear(v1s - v0s, b.cross(v1s + v0s), 1e-15));
}

// E6 — eq. (20): row 2, column 1 is printed −ω₃; the matrix is then not skew and ω̂v ≠ ω × v.
TEST(Errata, E6_Eq20HatHasTheWrongSignInRow2Column1) {
  const Eigen::Vector3d w = kAxis;
  Eigen::Matrix3d printed;
  printed << 0, -w(2), w(1),
             -w(2), 0, -w(0),
             -w(1), w(0), 0;
  const Eigen::Vector3d v(0.5, -0.2, 0.9);
  EXPECT_GT((printed + printed.transpose()).norm(), 0.1);  // not skew-symmetric
  EXPECT_GT((printed * v - w.cross(v)).norm(), 0.1);
  // Corrected: +ω₃ there, the pattern of eq. (17).
  Eigen::Matrix3d corrected = printed;
  corrected(1, 0) = w(2);
  EXPECT_TRUE(IsNear(corrected, hat(w), 0.0));
  EXPECT_TRUE(IsNear(corrected * v, w.cross(v), 1e-16));
}

// E7 — eqs. (13)–(14) give real c₂, c₃ only for e₃ = ē₂, which needs sin φ ≠ 0.
TEST(Errata, E7_Eq13And14AreRealOnlyWhenE3IsTheConjugateOfE2) {
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
  Eigen::Index k = 0;
  solver.eigenvalues().imag().maxCoeff(&k);
  const Eigen::Vector3cd e2 = solver.eigenvectors().col(k);
  // e₃ must be *an* eigenvector of λ₃; the notes only say "will be complex conjugates".
  const Eigen::Vector3cd e3_other_phase = std::polar(1.0, 0.7) * e2.conjugate();
  ASSERT_TRUE(IsNear(a * e3_other_phase, std::conj(solver.eigenvalues()(k)) * e3_other_phase, 1e-14));
  const ComplexPair printed = c2_c3_from_eigenvectors_eq13_14(e2, e3_other_phase);
  EXPECT_GT(printed.c2.imag().norm(), 0.1);  // not real
  const ComplexPair conj = c2_c3_from_eigenvectors_eq13_14(e2, e2.conjugate());
  EXPECT_LT(conj.c2.imag().norm() + conj.c3.imag().norm(), 1e-16);  // e₃ = ē₂: real

  // At φ = π (and φ = 0) the eigenvalue is repeated and real; e₂, e₃ are any two independent
  // real eigenvectors, and eq. (14) makes c₃ purely imaginary.
  const Eigen::Matrix3d half = exact_half_turn(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3cd x = Eigen::Vector3d::UnitX().cast<cd>();
  const Eigen::Vector3cd y = Eigen::Vector3d::UnitY().cast<cd>();
  ASSERT_TRUE(IsNear(half.cast<cd>() * x, -x, 0.0));
  ASSERT_TRUE(IsNear(half.cast<cd>() * y, -y, 0.0));
  EXPECT_GT(c2_c3_from_eigenvectors_eq13_14(x, y).c3.imag().norm(), 0.5);
  ASSERT_TRUE(IsNear(Eigen::Matrix3d::Identity().cast<cd>() * y, y, 0.0));  // φ = 0: same story
  // Corrected: the canonical real basis of in_plane_basis satisfies eqs. (15)–(16) there too.
  const InPlaneBasis basis = in_plane_basis(axis_angle_from_rotation(half));
  EXPECT_TRUE(IsNear(half * basis.c2, -basis.c2, 1e-16));
  EXPECT_TRUE(IsNear(half * basis.c3, -basis.c3, 1e-16));
  EXPECT_TRUE(IsNear(basis.c2.cross(basis.c3), Eigen::Vector3d::UnitZ(), 1e-16));
}

// E9 — §3.1 "A rotates vectors by φ about e₁": only about e₁ oriented as c₂ × c₃.
TEST(Errata, E9_Section31TheRotationIsRightHandedAboutC2CrossC3NotAnyE1) {
  const Eigen::Matrix3d a = generic_rotation();
  const double phi = std::acos((a.trace() - 1.0) / 2.0);  // eq. (9)
  const Eigen::Vector3d e1 = -kAxis;                      // a perfectly good eigenvector of λ₁ = 1
  ASSERT_TRUE(IsNear(a * e1, e1, 1e-15));
  EXPECT_GT((rotation_from_axis_angle(e1, phi) - a).norm(), 0.1);
  const InPlaneBasis c = *in_plane_basis_by_eigen_solver(a);  // eqs. (13)–(14), λ₂ = e^{+jφ}
  const Eigen::Vector3d oriented = c.c2.cross(c.c3).normalized();
  EXPECT_TRUE(IsNear(rotation_from_axis_angle(oriented, phi), a, 1e-13));
}

// E10 — §4 "b = tan(φ/2) e₁": only for the unit e₁ oriented as ω.
TEST(Errata, E10_Section4GibbsVectorNeedsTheUnitAxisOrientedAsOmega) {
  const Eigen::Matrix3d a = generic_rotation();
  const double t = std::tan(kPhi / 2);
  for (const Eigen::Vector3d& e1 : {Eigen::Vector3d(2.0 * kAxis), Eigen::Vector3d(-kAxis)}) {
    ASSERT_TRUE(IsNear(a * e1, e1, 1e-14));  // an eigenvector of λ₁ = 1
    EXPECT_GT((rotation_from_gibbs(t * e1) - a).norm(), 0.1);
  }
  EXPECT_TRUE(IsNear(rotation_from_gibbs(t * kAxis), a, 1e-15));
}

// E11 — eq. (12) writes the imaginary unit j, eq. (14) writes i. They must be the same root of −1.
TEST(Errata, E11_Eq12And14MixTheImaginaryUnitsIAndJ) {
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
  Eigen::Index k = 0;
  solver.eigenvalues().imag().maxCoeff(&k);  // λ₂ = cosφ + j sinφ, eq. (12)
  const Eigen::Vector3cd e2 = solver.eigenvectors().col(k);
  const Eigen::Vector3cd e3 = e2.conjugate();
  const cd j(0.0, 1.0);
  const Eigen::Vector3d c2 = (0.5 * (e2 + e3)).real();
  // Read as a different unit, the only other square root of −1 is i = −j: eq. (16) fails.
  const Eigen::Vector3d c3_other = ((-j / 2.0) * (e2 - e3)).real();
  EXPECT_GT((a * c3_other - (-c2 * std::sin(kPhi) + c3_other * std::cos(kPhi))).norm(), 0.1);
  // With i = j (one symbol, as this code writes it) eq. (16) holds.
  const Eigen::Vector3d c3 = ((j / 2.0) * (e2 - e3)).real();
  EXPECT_TRUE(IsNear(a * c3, -c2 * std::sin(kPhi) + c3 * std::cos(kPhi), 1e-14));
}

// E12 — §4 tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*| needs v₀ off the axis.
TEST(Errata, E12_Section4TanHalfAngleNeedsV0OffTheAxis) {
  const Eigen::Matrix3d a = reference_rotation(Eigen::Vector3d::UnitZ(), kPhi);
  const Eigen::Vector3d v0(0.0, 0.0, 2.0);  // on the axis: v₀* = v₁* = 0 exactly
  const Eigen::Vector3d v1 = a * v0;
  const Eigen::Vector3d v0s(v0.x(), v0.y(), 0.0);
  const Eigen::Vector3d v1s(v1.x(), v1.y(), 0.0);
  const double printed = (v1s - v0s).norm() / (v1s + v0s).norm();  // 0/0
  EXPECT_FALSE(std::abs(printed - std::tan(kPhi / 2)) < 1e-6) << printed;
  // Corrected: core reports the case, and any v₀ off the axis recovers φ.
  const Rhombus on_axis = rhombus_for_point(a, v0);
  EXPECT_FALSE(on_axis.angle_rad);
  EXPECT_NE(on_axis.angle_undefined_reason, nullptr);
  const Rhombus off_axis = rhombus_for_point(a, Eigen::Vector3d(1.0, 0.0, 2.0));
  ASSERT_TRUE(off_axis.angle_rad);
  EXPECT_NEAR(*off_axis.angle_rad, kPhi, 1e-15);
}

// E13 — eq. (9) fixes cos φ only: A and Aᵀ = A(ω, −φ) give the same "φ". The range φ ∈ [0, π]
// and the sign rule vee(A − Aᵀ) = 2 sinφ ω (ω oriented so that sinφ ≥ 0) settle it.
TEST(Errata, E13_Eq9FixesPhiOnlyUpToSign) {
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::Matrix3d at = a.transpose();  // the inverse rotation, A(ω, −φ) = A(−ω, φ)
  const double printed_a = std::acos((a.trace() - 1.0) / 2.0);
  const double printed_at = std::acos((at.trace() - 1.0) / 2.0);
  EXPECT_EQ(printed_a, printed_at);               // eq. (9) cannot tell them apart …
  EXPECT_GT((a - at).norm(), 1.0);                // … though they are different rotations
  EXPECT_GT((rotation_from_axis_angle(kAxis, -printed_a) - a).norm(), 1.0);  // −φ about ω also fits eq. (9)
  // Corrected: φ ∈ [0, π] and ω from the skew part separate them.
  const AxisAngle r = axis_angle_from_rotation(a), rt = axis_angle_from_rotation(at);
  EXPECT_NEAR(r.angle_rad, kPhi, 1e-15);
  EXPECT_NEAR(rt.angle_rad, kPhi, 1e-15);
  EXPECT_TRUE(IsNear(*r.axis, kAxis, 1e-15));
  EXPECT_TRUE(IsNear(*rt.axis, -kAxis, 1e-15));
  EXPECT_GT(vee(a - a.transpose()).dot(*r.axis), 0.0);  // 2 sinφ ω with sinφ > 0
}

// E14 — §2 "independent of any particular choice of P₀. Thus … for any y": d⁺ = (A + I)v₀ reaches
// every y only when A + I is invertible (φ ≠ π, det A = +1); otherwise (2) is shown only on a
// plane or a line.
TEST(Errata, E14_Section2ForAnyYNeedsAPlusIInvertible) {
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, 2) / 3.0;
  const Eigen::Matrix3d half_turn = exact_half_turn(w);
  const Eigen::Matrix3d reflection = kI - 2.0 * w * w.transpose();
  for (const auto& [m, rank] : {std::pair{half_turn, 1}, std::pair{reflection, 2}}) {
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(m + kI);
    EXPECT_EQ(lu.rank(), rank);  // the d⁺ of all points fill only a line / a plane
  }
  // A y that no d⁺ reaches: for the half turn d⁺ = 2(ω·v₀)ω ∥ ω, so y ⟂ ω is never a d⁺.
  const Eigen::Vector3d y = Eigen::Vector3d(2, -1, 0).normalized();
  ASSERT_NEAR(y.dot(w), 0.0, 1e-16);
  const Eigen::Vector3d best = (half_turn + kI).completeOrthogonalDecomposition().solve(y);
  EXPECT_GT(((half_turn + kI) * best - y).norm(), 0.9);
  // Corrected: for A + I invertible every y is a d⁺ (v₀ = (A + I)⁻¹ y).
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::Vector3d v0 = (a + kI).inverse() * y;
  EXPECT_TRUE(IsNear((a + kI) * v0, y, 1e-15));
}

// E15 — §4 "2Be₁ = 0 … b is parallel (or antiparallel) to e₁: b = ±c e₁": it gives b × e₁ = 0,
// i.e. b = c e₁ with c of either sign (the ± is already in c) when e₁ ≠ 0; it fixes neither c's
// sign nor its size, and at φ = 0 (B = 0) it holds for every e₁ and gives nothing.
TEST(Errata, E15_Section4CollinearityGivesNeitherSignNorAnythingAtPhiZero) {
  // φ = 0: every vector is an eigenvector of λ₁ = 1 and 2Be₁ = 0 for all of them; b = 0.
  const Eigen::Matrix3d b0 = *cayley_from_orthogonal(kI).matrix;
  auto rng = seeded_rng(1213);
  for (int n = 0; n < 20; ++n) {
    const Eigen::Vector3d e1 = random_unit_vector(rng);
    EXPECT_TRUE(IsNear(2.0 * b0 * e1, Eigen::Vector3d::Zero(), 0.0));
  }
  // φ ≠ 0: with the eigenvector e₁ = −ω, c = −tan(φ/2) < 0 — "b = +c e₁, c > 0" fails for it.
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::Vector3d b = vee(*cayley_from_orthogonal(a).matrix);
  const Eigen::Vector3d e1 = -kAxis;
  ASSERT_TRUE(IsNear(a * e1, e1, 1e-15));
  const double c = b.dot(e1) / e1.squaredNorm();
  EXPECT_LT(c, 0.0);
  EXPECT_TRUE(IsNear(b, c * e1, 1e-15));  // collinear: b = c e₁, sign carried by c
  EXPECT_NEAR(c, -std::tan(kPhi / 2), 1e-15);
}

// E16 — §4 tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*|: the denominator vanishes at φ = π (v₁* = −v₀*),
// where tan(φ/2) does not exist. φ = 2·atan2(|v₁* − v₀*|, |v₁* + v₀*|) covers [0, π].
TEST(Errata, E16_Section4TanHalfAngleDenominatorVanishesAtPi) {
  const Eigen::Matrix3d a = exact_half_turn(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d v0(1.0, 0.5, 0.3);
  const Eigen::Vector3d v1 = a * v0;
  const Eigen::Vector3d v0s(v0.x(), v0.y(), 0.0), v1s(v1.x(), v1.y(), 0.0);
  EXPECT_EQ((v1s + v0s).norm(), 0.0);
  const double printed = (v1s - v0s).norm() / (v1s + v0s).norm();
  EXPECT_TRUE(std::isinf(printed));  // tan(π/2) is no number
  // Corrected: the atan2 form is π, and core's rhombus angle is π.
  EXPECT_EQ(2.0 * std::atan2((v1s - v0s).norm(), (v1s + v0s).norm()), kPi);
  EXPECT_NEAR(*rhombus_for_point(a, v0).angle_rad, kPi, 1e-15);
}

// E17 — §4 A = (I − tan(φ/2) ω̂)⁻¹(I + tan(φ/2) ω̂) holds for −π < φ < π (mod 2π), not at φ = π.
TEST(Errata, E17_Section4CayleyFormHoldsOnlyForPhiBelowPi) {
  const Eigen::Vector3d w = kAxis;
  const double t = std::numeric_limits<double>::infinity();  // tan(π/2)
  const Eigen::Matrix3d printed = (kI - t * hat(w)).inverse() * (kI + t * hat(w));
  EXPECT_FALSE(printed.allFinite());
  EXPECT_FALSE(rotation_from_axis_angle_cayley(w, kPi));  // core refuses it and says so
  // Corrected: it holds below π, and Rodrigues covers π.
  EXPECT_TRUE(IsNear(*rotation_from_axis_angle_cayley(w, kPi - 1e-6), rotation_from_axis_angle(w, kPi - 1e-6), 1e-9));
  EXPECT_TRUE(IsNear(rotation_from_axis_angle(w, kPi), exact_half_turn(w), 1e-15));
}

// E18 — Rodrigues' formula A = I + sinφ ω̂ + (1 − cosφ) ω̂² needs |ω| = 1 (its derivation uses
// ω̂³ = −ω̂); it then holds for every φ, π included (unlike the form it is derived from, E17).
TEST(Errata, E18_RodriguesNeedsAUnitAxisAndHoldsAtPi) {
  const Eigen::Vector3d w = 2.0 * kAxis;  // "a vector collinear with the axis"
  const Eigen::Matrix3d wh = hat(w);
  const Eigen::Matrix3d printed = kI + std::sin(kPhi) * wh + (1.0 - std::cos(kPhi)) * wh * wh;
  EXPECT_GT((printed.transpose() * printed - kI).norm(), 1.0);  // not even orthogonal
  const Eigen::Matrix3d uh = hat(kAxis);
  EXPECT_TRUE(IsNear(kI + std::sin(kPhi) * uh + (1.0 - std::cos(kPhi)) * uh * uh, generic_rotation(), 1e-15));
  EXPECT_TRUE(IsNear(kI + std::sin(kPi) * uh + (1.0 - std::cos(kPi)) * uh * uh, exact_half_turn(kAxis), 1e-15));
}

// E19 — §3 "Let A be a 3 × 3 orthogonal matrix", then eqs. (8)–(12) as if for all of them: they
// need det A = +1. For det −1, cof(aᵢᵢ) = −aᵢᵢ and det A = −1, eq. (8) fails, and the
// eigenvalues are −1, e^{±jφ}.
TEST(Errata, E19_Section3Eqs8To12NeedDetPlusOne) {
  const Eigen::Matrix3d a = -generic_rotation();  // orthogonal, det −1
  ASSERT_NEAR(a.determinant(), -1.0, 1e-15);
  const CharacteristicPolynomial p = characteristic_polynomial(a);  // eq. (7)
  const double tr = a.trace();
  const auto eq8 = [tr](cd l) { return -(l - 1.0) * (l * l - l * (tr - 1.0) + 1.0); };
  EXPECT_GT(std::abs(p(cd(0.5, 0.0)) - eq8(cd(0.5, 0.0))), 0.1);
  EXPECT_GT(std::abs(p(cd(1.0, 0.0))), 0.1);  // λ = 1 is no eigenvalue
  // Corrected: for det −1, det(A − λI) = −(λ + 1)(λ² − (tr A + 1)λ + 1), with λ = −1 a root.
  const auto corrected = [tr](cd l) { return -(l + 1.0) * (l * l - l * (tr + 1.0) + 1.0); };
  for (const cd l : {cd(0.5, 0.0), cd(2.0, 0.0), cd(0.0, 1.0)}) EXPECT_LT(std::abs(p(l) - corrected(l)), 1e-14);
  EXPECT_TRUE(IsNear(cofactor_matrix(a), -a, 1e-15));
}

// Not an erratum (was E8): c₂, c₃ of eqs. (13)–(14) have length |e₂|/√2, but the notes never call
// them unit, and eqs. (15)–(16) hold at any scale of e₂.
TEST(Errata, NotAnErratum_Eq15And16HoldForC2C3AtAnyScale) {
  const Eigen::Matrix3d a = generic_rotation();
  const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(a);
  Eigen::Index k = 0;
  solver.eigenvalues().imag().maxCoeff(&k);
  for (const double scale : {1.0, 3.5, 1e-3}) {
    const Eigen::Vector3cd e2 = scale * solver.eigenvectors().col(k);
    const ComplexPair c = c2_c3_from_eigenvectors_eq13_14(e2, e2.conjugate());
    const Eigen::Vector3d c2 = c.c2.real(), c3 = c.c3.real();
    EXPECT_TRUE(IsNear(a * c2, c2 * std::cos(kPhi) + c3 * std::sin(kPhi), 1e-14 * scale));
    EXPECT_TRUE(IsNear(a * c3, -c2 * std::sin(kPhi) + c3 * std::cos(kPhi), 1e-14 * scale));
  }
}

}  // namespace
}  // namespace rotviz::core
