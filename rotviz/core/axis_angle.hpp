// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/axis_angle.hpp — Euler's theorem (notes §3.1) in numbers: angle φ and unit axis ω of a
/// rotation, and back (Rodrigues and the tan(φ/2) Cayley form of §4).
///
/// Conventions (every degenerate case has one):
///   - φ ∈ [0, π], from (cos(φ/2), sin(φ/2)) ∝ (1 + cosφ, sinφ) for φ ≤ π/2 and ∝ (sinφ, 1 − cosφ)
///     beyond, with sinφ = |vee(A − Aᵀ)|/2 (scaled, any magnitude) and cosφ = (tr A − 1)/2 —
///     eq. (9) gives only cos φ, whose arccos loses all precision near 0 and π. Both halves keep
///     their relative accuracy: φ = 1e-200 and π − φ = 1e-13 come out to rounding.
///   - ω is the unit axis about which A turns by +φ right-handedly: A = Rodrigues(ω, φ).
///     For φ ≤ π/2 it is vee(A − Aᵀ)/|vee(A − Aᵀ)| (= 2 sinφ ω, normalised).
///     For φ > π/2 it is the largest-diagonal column of the symmetric part
///     A + Aᵀ − (tr A − 1) I = 2(1 − cosφ) ωωᵀ, normalised, with its sign taken from
///     vee(A − Aᵀ) (ω · vee > 0).
///   - The thresholds are the data's own accuracy (tolerance.hpp), reported as skew_uncertainty:
///     |vee| at or below it (φ ≤ π/2) is φ = 0: no axis (axis is nullopt), sin(φ/2) = 0;
///     |ω · vee| at or below it (φ > π/2) is a half turn: φ = π, A = 2ωωᵀ − I does not know the
///     sign of ω, which is canonical — the first component with magnitude above
///     tol::canonical_sign_component is positive — and axis_sign_ambiguous is true.

#include <Eigen/Core>

#include <optional>

namespace rotviz::core {

struct AxisAngle {
  double angle_rad = 0.0;               ///< φ ∈ [0, π]
  std::optional<Eigen::Vector3d> axis;  ///< unit ω; nullopt when φ = 0 within skew_uncertainty
  bool axis_sign_ambiguous = false;     ///< true at a half turn (sign chosen canonically)
  /// sin(φ/2) and cos(φ/2) ≥ 0 straight from A (not from the rounded φ, which near π has lost
  /// the digits of π − φ): tan(φ/2) = sin_half/cos_half keeps its relative accuracy at both ends.
  double sin_half = 0.0, cos_half = 1.0;
  /// The absolute uncertainty of vee(A − Aᵀ) = 2 sinφ ω that decided the two ends (tolerance.hpp),
  /// so φ is known to about skew_uncertainty / 2 near 0 and near π.
  double skew_uncertainty = 0.0;
  /// The angle (radians) by which ω may be off: skew_uncertainty/|vee| for φ ≤ π/2, the symmetric
  /// part's uncertainty over 2(1 − cosφ) beyond; 0 without an axis.
  double axis_uncertainty_rad = 0.0;
};

/// φ and ω of A by the conventions above. Requires A to be a rotation (so3.hpp classify); a
/// slightly non-orthogonal A (within the classification tolerance) gives the φ, ω of its
/// skew and symmetric parts as written. entry_error is the error of A's entries beyond their
/// rounding, if known (analyze passes ‖AᵀA − I‖_F); it widens both thresholds.
AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& rotation, double entry_error = 0.0);

/// A half turn's axis with the canonical sign above: the first component of magnitude above
/// tol::canonical_sign_component + entry_error is positive.
Eigen::Vector3d canonical_half_turn_axis(const Eigen::Vector3d& unit_axis, double entry_error = 0.0);

/// Rodrigues, notes §4: A = I + sinφ ω̂ + (1 − cosφ) ω̂², with 1 − cosφ computed as
/// 2 sin²(φ/2) (no cancellation at small φ). Requires |ω| = 1; any real φ.
Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& unit_axis, double angle_rad);

/// §4, the tan(φ/2) form of Cayley's formula: A = (I − tan(φ/2) ω̂)⁻¹ (I + tan(φ/2) ω̂),
/// evaluated literally. Requires |ω| = 1. Does not exist at a half turn (φ = π + 2kπ), where
/// tan(φ/2) is infinite: nullopt when |cos(φ/2)| ≤ tol::half_turn_cos_half_angle.
std::optional<Eigen::Matrix3d> rotation_from_axis_angle_cayley(const Eigen::Vector3d& unit_axis,
                                                                double angle_rad);

/// The rotation vector r = φω (radians): |r| is the angle, r/|r| the axis; r = 0 is I.
/// Any finite r (angles beyond π wrap as Rodrigues does; the axis is scaled before it is
/// normalised, so subnormal and 1e308 components keep their direction).
Eigen::Matrix3d rotation_from_rotvec(const Eigen::Vector3d& rotvec_rad);

/// The Gibbs vector of §4, b = tan(φ/2) ω = (sin_half/cos_half) ω, so that B = b̂ is eq. (1)'s
/// matrix. b = 0 when there is no axis; nullopt at a half turn (axis_sign_ambiguous), where
/// tan(φ/2) is infinite. An AxisAngle built by hand (sin_half = 0 with an axis) uses tan(φ/2).
std::optional<Eigen::Vector3d> gibbs_from_axis_angle(const AxisAngle& axis_angle);

}  // namespace rotviz::core
