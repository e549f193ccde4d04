// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/cayley.hpp — Cayley's formula, notes §2 and §4: the skew-symmetric B of an orthogonal A,
/// and back. The Gibbs vector b is B's axial vector: B = b̂, B v = b × v (eq. 17).

#include <Eigen/Core>

#include <optional>

namespace rotviz::core {

/// Eq. (17): b̂ = [[0, −b₃, b₂], [b₃, 0, −b₁], [−b₂, b₁, 0]], so that b̂ v = b × v.
Eigen::Matrix3d hat(const Eigen::Vector3d& b);

/// Inverse of hat: (B₃₂, B₁₃, B₂₁). Requires B skew-symmetric (only those entries are read).
Eigen::Vector3d vee(const Eigen::Matrix3d& skew_b);

/// Either B, or why it does not exist (a static lower-case sentence).
struct CayleyResult {
  std::optional<Eigen::Matrix3d> matrix;
  const char* why_not = nullptr;  ///< nullptr exactly when matrix holds a value
};

/// Eq. (1): B = (A − I)(A + I)⁻¹. Requires A orthogonal (so3.hpp classify). Exists exactly when
/// A + I is invertible, which is NOT "any orthogonal matrix" (errata E3):
///   - det A = −1: every 3×3 orthogonal reflection has eigenvalue −1, so A + I is singular;
///   - det A = +1, φ = π: eigenvalues 1, −1, −1, again A + I is singular.
/// "Singular" is σ_min(A + I) ≤ tol::cayley_singular_ratio · σ_max(A + I) (an SVD; for a
/// rotation this ratio is cos(φ/2), see tolerance.hpp); the inverse is taken from the same SVD
/// (the 3×3 cofactor inverse fails near φ = π). The result is skew-symmetric.
CayleyResult cayley_from_orthogonal(const Eigen::Matrix3d& orthogonal_a);

/// Eq. (4), Cayley's formula: A = (I − B)⁻¹(I + B), literally (an explicit inverse). Requires B
/// skew; I − B is then always invertible (its eigenvalues are 1 and 1 ± i|b|).
Eigen::Matrix3d rotation_from_cayley_eq4(const Eigen::Matrix3d& skew_b);

/// §2, the other order: A = (I + B)(I − B)⁻¹; equal to eq. (4) because (I + B) and (I − B)⁻¹
/// commute. Requires B skew.
Eigen::Matrix3d rotation_from_cayley_other_order(const Eigen::Matrix3d& skew_b);

/// Eq. (4) in closed form for B = b̂: A = I + 2/(1 + |b|²) (b̂ + b̂²). Defined for every b; with
/// b = tan(φ/2) ω (§4) it is Rodrigues' formula, since 2/(1 + tan²(φ/2)) = 2cos²(φ/2).
Eigen::Matrix3d rotation_from_gibbs(const Eigen::Vector3d& b);

}  // namespace rotviz::core
