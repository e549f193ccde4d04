// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/eigen_analysis.hpp — notes §3: eigenvalues 1, e^{±jφ} of a rotation, its axis e₁, and a
/// real orthonormal basis c₂, c₃ of the plane the rotation turns (eqs. (5)–(16)).
///
/// The imaginary unit is written j, as in eq. (12); eq. (14) prints i for the same number.

#include <Eigen/Core>

#include <array>
#include <complex>
#include <optional>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::core {

/// Eq. (7): det(A − λI) = c3 λ³ + c2 λ² + c1 λ + c0 with c3 = −1, c2 = tr A,
/// c1 = −(cof(a₁₁) + cof(a₂₂) + cof(a₃₃)), c0 = det A. For A ∈ SO(3) it factors as eq. (8)/(10):
/// −(λ − 1)(λ² − 2cosφ λ + 1).
struct CharacteristicPolynomial {
  double c3 = -1.0, c2 = 0.0, c1 = 0.0, c0 = 0.0;
  /// Horner evaluation at a complex λ.
  std::complex<double> operator()(std::complex<double> lambda) const {
    return ((c3 * lambda + c2) * lambda + c1) * lambda + c0;
  }
};

/// Eq. (7)'s coefficients for any 3×3 A.
CharacteristicPolynomial characteristic_polynomial(const Eigen::Matrix3d& a);

/// Cofactor matrix: cof(a_ij) = (−1)^{i+j} · minor_ij. §3 shows cof(a_ij) = a_ij on SO(3); for an
/// orthogonal A with det −1 it is −a_ij (cof(A) = det(A) A⁻ᵀ in general).
Eigen::Matrix3d cofactor_matrix(const Eigen::Matrix3d& a);

/// Eqs. (11)–(12) in this order: λ₁ = 1, λ₂ = e^{+jφ}, λ₃ = e^{−jφ}. φ in radians.
std::array<std::complex<double>, 3> rotation_eigenvalues(double angle_rad);

/// The three eigenvalues of any finite A (roots of eq. (7)), complex. Computed on A / max|aᵢⱼ|
/// and scaled back, so every magnitude works (entries of 1e300 or subnormal). Order: the real
/// ones first, largest first, then a complex pair with the positive imaginary part first.
/// Iterative (Eigen's EigenSolver): for non-rotations, whose eigenvalues have no closed form.
std::array<std::complex<double>, 3> eigenvalues_of_any(const Eigen::Matrix3d& a);

/// The axis of rotation e₁ (eq. (11): A e₁ = e₁), as the unit ω of axis_angle_from_rotation —
/// oriented so that A turns by +φ about it (errata E9); nullopt at φ = 0. Requires a rotation.
std::optional<Eigen::Vector3d> rotation_axis_e1(const Eigen::Matrix3d& rotation);

/// A real orthonormal basis of the invariant plane D: |c₂| = |c₃| = 1, c₂ ⟂ c₃, c₂ × c₃ = ω, so
/// eqs. (15)–(16) hold: A c₂ = c₂ cosφ + c₃ sinφ, A c₃ = −c₂ sinφ + c₃ cosφ.
struct InPlaneBasis {
  Eigen::Vector3d c2;
  Eigen::Vector3d c3;
};

/// Closed form, canonical at every φ (eqs. (13)–(14) break at φ = 0 and π, where the eigenvalue
/// is repeated and real; this choice does not):
///   - with an axis ω: k = the first index of the smallest |ω_k|,
///     c₂ = (e_k − (ω·e_k) ω)/|…|, c₃ = ω × c₂;
///   - without an axis (φ = 0, A = I): c₂ = e_x, c₃ = e_y (any basis is invariant).
InPlaneBasis in_plane_basis(const AxisAngle& axis_angle);

/// Eqs. (13)–(14) literally, for eigenvectors e₂ (of λ₂) and e₃ (of λ₃) as given:
/// c₂ = ½(e₂ + e₃), c₃ = (j/2)(e₂ − e₃). They are real only when e₃ = ē₂ (errata E6).
struct ComplexPair {
  Eigen::Vector3cd c2;
  Eigen::Vector3cd c3;
};
ComplexPair c2_c3_from_eigenvectors_eq13_14(const Eigen::Vector3cd& e2, const Eigen::Vector3cd& e3);

/// Eqs. (13)–(14) with e₃ = ē₂ (so c₂ = Re e₂, c₃ = −Im e₂), rescaled by √2/|e₂| to unit length
/// (the printed vectors have length |e₂|/√2). Requires e₂ an eigenvector of λ₂ = e^{+jφ} with
/// sinφ > 0; then c₂ × c₃ = ω.
InPlaneBasis in_plane_basis_from_eigenvector(const Eigen::Vector3cd& e2);

/// The independent route, for tests and teaching: Eigen::ComplexEigenSolver on A, λ₂ = the
/// eigenvalue with the largest imaginary part, its eigenvector e₂, then
/// in_plane_basis_from_eigenvector. nullopt when that imaginary part (sinφ) is
/// ≤ tol::zero_angle_rad, i.e. at φ = 0 or π, where λ₂ is real and e₂ is not determined.
/// Iterative: not for hot paths.
std::optional<InPlaneBasis> in_plane_basis_by_eigen_solver(const Eigen::Matrix3d& rotation);

}  // namespace rotviz::core
