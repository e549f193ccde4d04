// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/so3.hpp — is a 3×3 matrix a rotation? Notes §1: A is orthogonal when AᵀA = I, then
/// det A = ±1; det +1 is a rotation (SO(3)), det −1 a reflection.

#include <Eigen/Core>

#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

/// ‖AᵀA − I‖_F (Frobenius). Zero exactly when A is orthogonal (notes §1).
double orthogonality_residual(const Eigen::Matrix3d& a);

/// det A by the cofactor expansion along the first row.
double determinant(const Eigen::Matrix3d& a);

enum class Classification { rotation, reflection, not_orthogonal };

/// rotation: ‖AᵀA − I‖_F ≤ tol.frobenius and |det A − 1| ≤ tol.determinant;
/// reflection: the same with |det A + 1|; otherwise not_orthogonal. Never repairs A.
Classification classify(const Eigen::Matrix3d& a, const OrthogonalityTolerance& tol = {});

/// The same decision from an already computed residual ‖AᵀA − I‖_F and det A.
Classification classify(double orthogonality_residual, double determinant,
                        const OrthogonalityTolerance& tol = {});

/// "rotation", "reflection" or "not_orthogonal".
const char* to_string(Classification c);

/// The rotation R ∈ SO(3) nearest to A in Frobenius norm: A = UΣVᵀ (SVD),
/// R = U diag(1, 1, det(UVᵀ)) Vᵀ. Only called when the user asks for it; core never projects a
/// matrix implicitly. For singular A the result is one of several equally near rotations.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& a);

/// nearest_rotation with the question whether it is the only one. With A = UΣVᵀ, σ₁ ≥ σ₂ ≥ σ₃,
/// max tr(RᵀA) over SO(3) is σ₁ + σ₂ ± σ₃ and its maximiser is unique exactly when
///   σ₂ > 0 (rank ≥ 2), and, if det(UVᵀ) < 0 (the sign flip falls on σ₃), σ₂ > σ₃.
/// Where A's det is rounding (σ₃ ≈ 0) both signs give the same R, so that needs no rule of its
/// own. "> 0" and "σ₂ > σ₃" are judged at the SVD's accuracy, 8ε·σ₁. not_unique_reason is
/// nullptr when unique; otherwise it says which case (the zero matrix, rank one, a repeated
/// smallest singular value with det A < 0 such as diag(1, 1, −1)) and `rotation` is the one
/// U diag(1, 1, det(UVᵀ)) Vᵀ picks.
struct NearestRotation {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d singular_values;  ///< σ₁ ≥ σ₂ ≥ σ₃
  const char* not_unique_reason = nullptr;
  bool sign_flipped = false;  ///< det(UVᵀ) < 0: the flip falls on σ₃
  /// The rotation's attainable accuracy (entries, absolute): ε·σ₁/(σ₂ − σ₃) when the sign is
  /// flipped, ε·σ₁/(σ₂ + σ₃) otherwise — the rotation moves by 1/gap per unit change of A, so
  /// it degrades as A nears the non-unique cases above. Infinite there.
  double accuracy = 0.0;
};
NearestRotation nearest_rotation_checked(const Eigen::Matrix3d& a);

}  // namespace rotviz::core
