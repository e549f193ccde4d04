// SPDX-License-Identifier: MIT
#include "rotviz/core/rhombus.hpp"

#include <cmath>
#include <limits>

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
  // Judged and measured on the point scaled to unit size (the relation is homogeneous): the
  // squares of a point of size 1e-200 underflow, and it is no nearer the axis than one of size 1.
  const double size = v0.cwiseAbs().maxCoeff();
  const Eigen::Vector3d p0 = size > 0.0 ? Eigen::Vector3d(*r.v0_star / size) : Eigen::Vector3d::Zero();
  const Eigen::Vector3d p1 = size > 0.0 ? Eigen::Vector3d(*r.v1_star / size) : Eigen::Vector3d::Zero();
  const double unit_size = size > 0.0 ? (v0 / size).norm() : 0.0;
  // A subnormal point carries fewer digits: its components are known to denorm_min / size.
  const double point_rounding = size > 0.0 ? 4.0 * std::numeric_limits<double>::denorm_min() / size : 0.0;
  if (!(p0.norm() > (tol::on_axis_relative + axis_angle.axis_uncertainty_rad + point_rounding) * unit_size)) {
    r.angle_undefined_reason = "v0 lies on the rotation axis: its projection onto D is zero";
    return r;
  }
  r.angle_rad = 2.0 * std::atan2((p1 - p0).norm(), (p1 + p0).norm());
  return r;
}

Rhombus rhombus_for_point(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& v0) {
  return rhombus_for_point(rotation, axis_angle_from_rotation(rotation), v0);
}

}  // namespace rotviz::core
