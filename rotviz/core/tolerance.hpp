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

/// The unit round-off of double: a stored number is exact to this relative to itself.
inline constexpr double rounding = 2.220446049250313e-16;  // = std::numeric_limits<double>::epsilon()

/// Near φ = 0 the skew part vee(A − Aᵀ) = 2 sinφ ω is the difference of two small off-diagonal
/// entries (a₃₂ − a₂₃, …), each exact to half an ulp of itself, so its uncertainty is
/// ε·|(|a₃₂| + |a₂₃|, |a₁₃| + |a₃₁|, |a₂₁| + |a₁₂|)| plus the entries' own error beyond rounding
/// (estimated by the orthogonality residual). This is relative, not absolute: I + 1e-200 ω̂ still
/// carries ω to 1e-16. The axis exists when |vee| exceeds that uncertainty; otherwise φ = 0
/// within it (axis_angle.hpp). Nothing here is a fixed angle.
///
/// Near φ = π the skew part is the difference of two entries of size up to max|aᵢⱼ| whose
/// rounding in any computation of A is absolute: the uncertainty is this · max|aᵢⱼ| plus the
/// entries' error. 8ε is a few roundings of each of the two entries. The sign of ω is read from
/// ω · vee when that exceeds the uncertainty, i.e. for π − φ above ~4ε ≈ 9e-16 — so 180°
/// (π rounded to a double, 1.2e-16 short of π) is a half turn, π − 1e-13 is not.
inline constexpr double half_turn_skew_rounding = 8.0 * rounding;

/// At a half turn the sign of ω is canonical: the first component of magnitude above this (plus
/// the entries' error) is positive. A component that is exactly zero in exact arithmetic comes
/// out as ±ε at most; one of 1e-10 is data and decides the sign.
inline constexpr double canonical_sign_component = half_turn_skew_rounding;

/// A + I counts as singular when σ_min(A + I) ≤ this · σ_max(A + I). For a rotation the
/// singular values of A + I are 2, 2cos(φ/2), 2cos(φ/2), so the ratio is cos(φ/2) ≈ (π − φ)/2:
/// a quarter of half_turn_skew_rounding makes "eq. (1) does not exist" coincide with "half turn"
/// (π − φ ≲ 4ε) above.
inline constexpr double cayley_singular_ratio = 0.25 * half_turn_skew_rounding;

/// |cos(φ/2)| at or below this counts as a half turn when the angle is given, not measured
/// (tan(φ/2) form of §4). cos(φ/2) ≈ (π − φ)/2 near π, so this is the same line as above.
inline constexpr double half_turn_cos_half_angle = 0.25 * half_turn_skew_rounding;

/// Only for the iterative eigen-solver route of eqs. (13)–(14) (in_plane_basis_by_eigen_solver):
/// sin φ of a solver's eigenvalue at or below this counts as a real (repeated) eigenvalue. The
/// solver's eigenvalues carry ~1e-15 absolute error, so below 1e-12 its e₂ is mostly rounding.
inline constexpr double zero_angle_rad = 1e-12;

/// A point v0 counts as on the rotation axis when |v0*| ≤ (this + the axis's own angular
/// uncertainty) · |v0| (v0* = projection of v0 onto D, computed with ~2ε·|v0| absolute error):
/// the projection is then rounding and the rhombus angle 2·atan2(|v1*−v0*|, |v1*+v0*|) means
/// nothing. Relative to |v0|, so a point of size 1e-200 is judged like one of size 1.
inline constexpr double on_axis_relative = 4.0 * rounding;

/// Outside [plain_norm_min, plain_norm_max] a vector's norm is taken with Eigen's stableNorm()
/// instead of the plain sqrt(Σ x²): squares of components beyond 1e154 overflow and below
/// 1e-154 underflow. 1e±150 leaves a margin for the 3–4 terms of the sum. Not an accuracy
/// threshold: both routes give the same norm where both work.
inline constexpr double plain_norm_min = 1e-150;
inline constexpr double plain_norm_max = 1e150;

}  // namespace tol
}  // namespace rotviz::core
