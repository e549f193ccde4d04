// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/rhombus.hpp — the rhombus of notes §2 and §4 for one point v₀ of the body.
///
/// v₁ = A v₀; d⁺ = v₁ + v₀ = (A + I) v₀ and d⁻ = v₁ − v₀ = (A − I) v₀ are the diagonals of the
/// rhombus with sides v₀, v₁; |v₁| = |v₀| makes them orthogonal, and d⁻ = B d⁺ = b × d⁺ (eq. (1);
/// the notes' "v₁ − v₀ = b × (v₁ − v₀)" and eq. (19) have a sign error, errata E5).
/// v₀*, v₁* are the projections onto the invariant plane D through C (the origin), ⟂ ω:
/// v* = v − (ω·v) ω. Then tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*| (§4), which needs v₀ off the axis.

#include <Eigen/Core>

#include <optional>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::core {

struct Rhombus {
  Eigen::Vector3d v0, v1, d_plus, d_minus;
  /// Projections onto D; nullopt when A has no axis (φ = 0: D is not determined).
  std::optional<Eigen::Vector3d> v0_star, v1_star;
  /// φ recovered as 2·atan2(|v₁* − v₀*|, |v₁* + v₀*|) (the tan(φ/2) relation, well defined at
  /// φ = π too); nullopt with angle_undefined_reason when there is no axis or v₀ is on it.
  std::optional<double> angle_rad;
  const char* angle_undefined_reason = nullptr;
};

/// The rhombus of `rotation` (with its axis_angle_from_rotation) for point v0. v₀ is on the
/// axis when |v₀*| ≤ (tol::on_axis_relative + the axis's uncertainty) · |v₀| (this includes
/// v₀ = 0); both sides and the angle are taken on v₀ scaled to unit size, so any magnitude works.
Rhombus rhombus_for_point(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle,
                          const Eigen::Vector3d& v0);

/// The same, computing the axis and angle.
Rhombus rhombus_for_point(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& v0);

}  // namespace rotviz::core
