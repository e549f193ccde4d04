// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/quaternion.hpp — unit quaternions q = (w, x, y, z) = (cos(φ/2), sin(φ/2) ω).
/// Not in the notes; rotviz offers it because users paste quaternions.

#include <Eigen/Core>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::core {

struct Quaternion {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

/// q = (cos(φ/2), sin(φ/2) ω) with φ, ω of axis_angle_from_rotation, so w ≥ 0 (φ ∈ [0, π]);
/// at w = 0 (half turn) the axis carries the canonical sign of axis_angle.hpp. Without an axis
/// (φ = 0 within the data's accuracy) q = (1, 0, 0, 0). Taken from sin(φ/2), cos(φ/2) of A, so
/// a tiny angle keeps its digits (q = (1, 5e-201 ω) for φ = 1e-200).
/// Requires A to be a rotation.
Quaternion quaternion_from_rotation(const Eigen::Matrix3d& rotation);

/// The same, reusing an already computed axis_angle_from_rotation(rotation).
Quaternion quaternion_from_rotation(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle);

/// φ, ω, sin(φ/2), cos(φ/2) of a unit quaternion with w ≥ 0, read off it directly: φ = 2·atan2(|v|, w),
/// ω = v/|v| (none for v = 0), a half turn exactly when w = 0 (then ω's sign is canonical). Its
/// uncertainties are left 0: they are the matrix's (analysis.hpp keeps those of A).
AxisAngle axis_angle_from_unit_quaternion(const Quaternion& q);

/// The rotation of q/|q|: A = I + 2w q̂ᵥ + 2 q̂ᵥ² with qᵥ = (x, y, z) (Euler–Rodrigues).
/// Requires q ≠ 0 and finite (spec.hpp rejects a zero quaternion with InvalidInput).
Eigen::Matrix3d rotation_from_nonzero_quaternion(const Quaternion& q);

}  // namespace rotviz::core
