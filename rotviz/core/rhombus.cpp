// SPDX-License-Identifier: MIT
#include "rotviz/core/rhombus.hpp"

#include <cmath>

#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

Rhombus rhombus_for_point(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle,
                          const Eigen::Vector3d& v0) {
  Rhombus r;
  r.v0 = v0;
  r.v1 = rotation * v0;
  r.d_plus = r.v1 + v0;
  r.d_minus = r.v1 - v0;
  if (!axis_angle.axis) {
    r.angle_undefined_reason = "φ = 0: there is no axis, so the plane D is not determined";
    return r;
  }
  const Eigen::Vector3d& w = *axis_angle.axis;
  r.v0_star = v0 - w.dot(v0) * w;
  r.v1_star = r.v1 - w.dot(r.v1) * w;
  if (r.v0_star->norm() <= tol::on_axis_relative * v0.norm()) {
    r.angle_undefined_reason = "v0 lies on the rotation axis: its projection onto D is zero";
    return r;
  }
  r.angle_rad = 2.0 * std::atan2((*r.v1_star - *r.v0_star).norm(), (*r.v1_star + *r.v0_star).norm());
  return r;
}

Rhombus rhombus_for_point(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& v0) {
  return rhombus_for_point(rotation, axis_angle_from_rotation(rotation), v0);
}

}  // namespace rotviz::core
