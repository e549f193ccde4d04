// SPDX-License-Identifier: MIT
#include "rotviz/core/quaternion.hpp"

#include <cassert>
#include <cmath>

#include "rotviz/core/cayley.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

Quaternion quaternion_from_rotation(const Eigen::Matrix3d& rotation) {
  return quaternion_from_rotation(rotation, axis_angle_from_rotation(rotation));
}

Quaternion quaternion_from_rotation(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle) {
  if (!axis_angle.axis) {
    const Eigen::Vector3d v = 0.25 * vee(rotation - rotation.transpose());
    const double n = std::sqrt(1.0 + v.squaredNorm());
    return {1.0 / n, v.x() / n, v.y() / n, v.z() / n};
  }
  const double s = std::sin(0.5 * axis_angle.angle_rad);
  const Eigen::Vector3d& w = *axis_angle.axis;
  return {std::cos(0.5 * axis_angle.angle_rad), s * w.x(), s * w.y(), s * w.z()};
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
