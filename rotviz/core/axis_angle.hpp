// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/axis_angle.hpp — Euler's theorem (notes §3.1) in numbers: angle φ and unit axis ω of a
/// rotation, and back (Rodrigues and the tan(φ/2) Cayley form of §4).
///
/// Conventions (every degenerate case has one):
///   - φ ∈ [0, π], from φ = atan2(|vee(A − Aᵀ)|/2, (tr A − 1)/2) — eq. (9) gives only cos φ,
///     whose arccos loses all precision near 0 and π; sin φ comes from the skew part.
///   - ω is the unit axis about which A turns by +φ right-handedly: A = Rodrigues(ω, φ).
///     For φ ≤ π/2 it is vee(A − Aᵀ)/|vee(A − Aᵀ)| (= 2 sinφ ω, normalised).
///     For φ > π/2 it is the largest-diagonal column of the symmetric part
///     A + Aᵀ − (tr A − 1) I = 2(1 − cosφ) ωωᵀ, normalised, with its sign taken from
///     vee(A − Aᵀ) (ω · vee > 0) while π − φ > tol::half_turn_rad.
///   - π − φ ≤ tol::half_turn_rad (a half turn): A = 2ωωᵀ − I does not know the sign of ω. The
///     sign is canonical — the first component with magnitude > tol::canonical_sign_component
///     is positive — and axis_sign_ambiguous is true (−ω is equally right).
///   - φ ≤ tol::zero_angle_rad: no axis (every vector is fixed); axis is nullopt.

#include <Eigen/Core>

#include <optional>

namespace rotviz::core {

struct AxisAngle {
  double angle_rad = 0.0;               ///< φ ∈ [0, π]
  std::optional<Eigen::Vector3d> axis;  ///< unit ω; nullopt when φ ≤ tol::zero_angle_rad
  bool axis_sign_ambiguous = false;     ///< true at a half turn (sign chosen canonically)
};

/// φ and ω of A by the conventions above. Requires A to be a rotation (so3.hpp classify); a
/// slightly non-orthogonal A (within the classification tolerance) gives the φ, ω of its
/// skew and symmetric parts as written.
AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& rotation);

/// Rodrigues, notes §4: A = I + sinφ ω̂ + (1 − cosφ) ω̂², with 1 − cosφ computed as
/// 2 sin²(φ/2) (no cancellation at small φ). Requires |ω| = 1; any real φ.
Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& unit_axis, double angle_rad);

/// §4, the tan(φ/2) form of Cayley's formula: A = (I − tan(φ/2) ω̂)⁻¹ (I + tan(φ/2) ω̂),
/// evaluated literally. Requires |ω| = 1. Does not exist at a half turn (φ = π + 2kπ), where
/// tan(φ/2) is infinite: nullopt when |cos(φ/2)| ≤ tol::half_turn_cos_half_angle.
std::optional<Eigen::Matrix3d> rotation_from_axis_angle_cayley(const Eigen::Vector3d& unit_axis,
                                                                double angle_rad);

/// The rotation vector r = φω (radians): |r| is the angle, r/|r| the axis; r = 0 is I.
/// Any finite r (angles beyond π wrap as Rodrigues does).
Eigen::Matrix3d rotation_from_rotvec(const Eigen::Vector3d& rotvec_rad);

/// The Gibbs vector of §4, b = tan(φ/2) ω, so that B = b̂ is eq. (1)'s matrix. b = 0 when there
/// is no axis; nullopt at a half turn (axis_sign_ambiguous), where tan(φ/2) is infinite.
std::optional<Eigen::Vector3d> gibbs_from_axis_angle(const AxisAngle& axis_angle);

}  // namespace rotviz::core
