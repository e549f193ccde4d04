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
///
/// Over n factors the rule is folded as that quaternion product, unnormalised, (w, v) ∝ (1, b):
/// a partial product that is a half turn (w = 0, "1 − b·bₖ = 0" at step k) does not stop it, and
/// a half-turn factor enters as (0, ω). Every component is a sum of four products, evaluated
/// with an error-free product (fma) and summed compensated, so the rule is exact to a few ε for
/// the factors as given, however much 1 − b₁·b₂ cancels: only the factors' own errors are
/// amplified, by the condition number (Σ|terms of w|)/|w|.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

#include "rotviz/core/quaternion.hpp"

namespace rotviz::core {

/// One factor of a product, as the rule sees it.
struct CompositionFactor {
  std::optional<Eigen::Vector3d> gibbs;           ///< bₖ; nullopt for a half turn or a non-rotation
  std::optional<Eigen::Vector3d> half_turn_axis;  ///< ω of a half-turn factor (gibbs is nullopt)
  double relative_error = 0.0;                    ///< of bₖ: 0 when bₖ is the input itself
};

struct GibbsComposition {
  std::optional<Eigen::Vector3d> gibbs;
  const char* undefined_reason = nullptr;  ///< nullptr exactly when gibbs holds a value
  /// The steps k ≥ 2 at which the partial product Aₖ ⋯ A₁ is a half turn (w = 0 exactly);
  /// the fold went on past them as quaternions.
  std::vector<std::size_t> half_turn_steps;
  /// (Σ|terms|)/|w| of the last step's scalar part, 1 − b·bₙ: how much it amplifies the
  /// factors' errors (1 for commuting small turns, 2e14 for b₁·b₂ = 1 − 1e-14). Infinite at w = 0.
  double condition_number = 1.0;
  /// Relative accuracy of gibbs: 4ε (the compensated last step) plus the factors' errors and
  /// the intermediate products' rounding, normwise on the quaternions, times |q|/|w| + |q|/|v|.
  double relative_accuracy = 0.0;
  /// The product's unit quaternion (w ≥ 0), from the same fold; nullopt if a factor is not a rotation.
  std::optional<Quaternion> quaternion;
};

/// The Gibbs vector of A₂A₁ (first b₁, then b₂) by the rule above, compensated. Undefined only
/// where 1 − b₁·b₂ is exactly 0 for these doubles.
GibbsComposition compose_gibbs(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2);

/// The rule folded over factors in the order they act (first factors[0]).
GibbsComposition compose_gibbs(const std::vector<CompositionFactor>& factors_in_order);

/// The same for factors given by their Gibbs vectors alone (exact: relative_error 0); a factor
/// without one makes the whole undefined.
GibbsComposition compose_gibbs(const std::vector<std::optional<Eigen::Vector3d>>& factors_in_order);

/// A = A_n ⋯ A₂A₁ for factors in the order they act.
Eigen::Matrix3d compose_matrices(const std::vector<Eigen::Matrix3d>& factors_in_order);

}  // namespace rotviz::core
