// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/composition.hpp — products of rotations in the notes' parameters (not in the
/// notes; lecturers teach rotations as products).
///
/// Order: "first A₁, then A₂" is A = A₂A₁ (A acts on column vectors, v₁ = A v₀). With the
/// quaternions q ∝ (1, b) of b = tan(φ/2) ω, q = q₂q₁ = (1 − b₂·b₁, b₁ + b₂ + b₂ × b₁), so the
/// Gibbs vector of A₂A₁ is
///     b = (b₁ + b₂ + b₂ × b₁) / (1 − b₁·b₂),
/// which does not exist where 1 − b₁·b₂ = 0: there the product is a half turn (tan(φ/2) = ∞).

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace rotviz::core {

struct GibbsComposition {
  std::optional<Eigen::Vector3d> gibbs;
  const char* undefined_reason = nullptr;  ///< nullptr exactly when gibbs holds a value
};

/// The Gibbs vector of A₂A₁ (first b₁, then b₂) by the rule above. "1 − b₁·b₂ = 0" is judged
/// at its rounding, 4ε(1 + |b₁·b₂|).
GibbsComposition compose_gibbs(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// The rule folded over factors in the order they act (first factors[0]); a factor without a
/// Gibbs vector (a half turn, a non-rotation) makes the whole undefined, with its reason.
GibbsComposition compose_gibbs(const std::vector<std::optional<Eigen::Vector3d>>& factors_in_order);

/// A = A_n ⋯ A₂A₁ for factors in the order they act.
Eigen::Matrix3d compose_matrices(const std::vector<Eigen::Matrix3d>& factors_in_order);

}  // namespace rotviz::core
