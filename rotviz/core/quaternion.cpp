// SPDX-License-Identifier: MIT
#include "rotviz/core/quaternion.hpp"

#include <cassert>
#include <cmath>

#include "rotviz/core/cayley.hpp"
#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

Quaternion quaternion_from_rotation(const Eigen::Matrix3d& rotation) {
  return quaternion_from_rotation(rotation, axis_angle_from_rotation(rotation));
}

Quaternion quaternion_from_rotation(const Eigen::Matrix3d& /*rotation*/, const AxisAngle& axis_angle) {
  if (!axis_angle.axis) return {};  // φ = 0 within the data's accuracy (axis_angle.hpp)
  const Eigen::Vector3d& w = *axis_angle.axis;
  // The halves straight from A (axis_angle.hpp); a hand-built AxisAngle has only φ.
  const bool measured = axis_angle.sin_half > 0.0;
  const double c = measured ? axis_angle.cos_half : std::cos(0.5 * axis_angle.angle_rad);
  const double s = measured ? axis_angle.sin_half : std::sin(0.5 * axis_angle.angle_rad);
  return {c, s * w.x(), s * w.y(), s * w.z()};
}

AxisAngle axis_angle_from_unit_quaternion(const Quaternion& q) {
  AxisAngle out;
  const Eigen::Vector3d v(q.x, q.y, q.z);
  const double s = scaled_norm(v);
  if (s == 0.0) return out;  // φ = 0: no axis
  out.sin_half = s;
  out.cos_half = q.w;
  out.angle_rad = 2.0 * std::atan2(s, q.w);
  out.axis = unit_direction(v);
  if (q.w == 0.0) {
    out.axis = canonical_half_turn_axis(*out.axis);
    out.axis_sign_ambiguous = true;
  }
  return out;
}

Eigen::Matrix3d rotation_from_nonzero_quaternion(const Quaternion& q) {
  Eigen::Vector4d v(q.w, q.x, q.y, q.z);
  double n = v.norm();
  if (!(n >= tol::plain_norm_min && n <= tol::plain_norm_max)) {
    // Scaled by its largest component first: even stableNorm overflows for four components near
    // DBL_MAX (1e308 each: the norm 2e308 is not a double), and v / inf would be the identity.
    v /= v.cwiseAbs().maxCoeff();
    n = v.norm();
  }
  assert(n > 0.0 && std::isfinite(n));
  v /= n;
  const Eigen::Matrix3d qh = hat(v.tail<3>());
  return Eigen::Matrix3d::Identity() + (2.0 * v(0)) * qh + 2.0 * (qh * qh);
}

}  // namespace rotviz::core
