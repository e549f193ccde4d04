// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/tolerance.hpp — the one home of every epsilon in rotviz_core.
///
/// Each number carries the reason it is that number. Code elsewhere in core/ must not invent
/// its own thresholds; add one here instead.
///
/// Scale of rounding error: double precision has ε = 2.2e-16. A rotation matrix has entries of
/// size ≤ 1, so an entry computed in a handful of operations carries ~1e-16 absolute error.

namespace rotviz::core {

/// How far a matrix may be from orthogonal and still be classified as a rotation or a
/// reflection (so3.hpp). Callers may raise it; core never does so on their behalf.
struct OrthogonalityTolerance {
  /// Bound on ‖AᵀA − I‖_F. A matrix typed with ~7 significant digits has entries off by at
  /// most 5e-8; with E that error, ‖AᵀA − I‖_F ≈ ‖AᵀE + EᵀA‖_F ≲ 2·‖E‖_F ≤ 2·3·5e-8 = 3e-7,
  /// which passes. Independent noise of 1e-6 per entry gives a few 1e-6, which does not: such
  /// a matrix is "not_orthogonal" unless the caller raises this or asks for nearest_rotation.
  double frobenius = 1e-6;
  /// Bound on |det A − (±1)|. Same budget: det(A + E) − det A ≈ tr(cof(A)ᵀE), which for the
  /// 7-digit case is ≲ 9·5e-8 = 4.5e-7.
  double determinant = 1e-6;
};

namespace tol {

/// φ at or below this (radians) counts as no rotation: there is no axis. vee(A − Aᵀ) = 2 sinφ ω
/// has ~1e-16 absolute rounding error, so the axis taken from it has relative error ≈ 1e-16/φ;
/// at φ = 1e-12 that is 1e-4, below it the "axis" is mostly rounding.
inline constexpr double zero_angle_rad = 1e-12;

/// π − φ at or below this (radians) counts as a half turn. There sinφ ≈ π − φ drowns in the
/// ~1e-16 rounding of A − Aᵀ, so the sign of ω cannot be read from A (it is chosen
/// canonically), tan(φ/2) ≈ 2/(π − φ) exceeds 2e12, and A + I is numerically singular. It is
/// kept equal to zero_angle_rad so that the two ends of [0, π] are treated alike.
inline constexpr double half_turn_rad = 1e-12;

/// A + I counts as singular when σ_min(A + I) ≤ this · σ_max(A + I). For a rotation the
/// singular values of A + I are 2, 2cos(φ/2), 2cos(φ/2), so the ratio is cos(φ/2) ≈ (π − φ)/2:
/// half of half_turn_rad makes "Cayley does not exist" coincide with "half turn" above.
inline constexpr double cayley_singular_ratio = 0.5 * half_turn_rad;

/// |cos(φ/2)| at or below this counts as a half turn when the angle is given, not measured
/// (tan(φ/2) form of §4). cos(φ/2) ≈ (π − φ)/2 near π, so this is the same line as above.
inline constexpr double half_turn_cos_half_angle = 0.5 * half_turn_rad;

/// When the axis sign must be chosen canonically (φ = π), components of ω with magnitude at or
/// below this are treated as zero: a component that is exactly zero in exact arithmetic comes
/// out as ±1e-16, and its sign would otherwise decide the axis direction by rounding.
inline constexpr double canonical_sign_component = 1e-9;

/// A point v0 counts as on the rotation axis when |v0*| ≤ this · |v0| (v0* = projection of v0
/// onto the invariant plane D). The rhombus angle 2·atan2(|v1*−v0*|, |v1*+v0*|) then has
/// absolute error ≈ 1e-16 / (|v0*|/|v0|) ≥ 1e-7 rad: below this it no longer means anything.
inline constexpr double on_axis_relative = 1e-9;

/// Outside [plain_norm_min, plain_norm_max] a vector's norm is taken with Eigen's stableNorm()
/// instead of the plain sqrt(Σ x²): squares of components beyond 1e154 overflow and below
/// 1e-154 underflow. 1e±150 leaves a margin for the 3–4 terms of the sum. Not an accuracy
/// threshold: both routes give the same norm where both work.
inline constexpr double plain_norm_min = 1e-150;
inline constexpr double plain_norm_max = 1e150;

}  // namespace tol
}  // namespace rotviz::core
