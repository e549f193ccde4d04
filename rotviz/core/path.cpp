// SPDX-License-Identifier: MIT
#include "rotviz/core/path.hpp"

#include <cmath>

#include "rotviz/core/cayley.hpp"

namespace rotviz::core {

GeodesicPath::GeodesicPath(const Eigen::Matrix3d& rotation)
    : GeodesicPath(rotation, axis_angle_from_rotation(rotation)) {}

GeodesicPath::GeodesicPath(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle)
    : rotvec_(axis_angle.axis ? Eigen::Vector3d(axis_angle.angle_rad * *axis_angle.axis)
                              : Eigen::Vector3d(0.5 * vee(rotation - rotation.transpose()))) {}

Eigen::Matrix3d GeodesicPath::at(double t) const { return rotation_from_rotvec(t * rotvec_); }

double GeodesicPath::angle_at(double t) const { return t * rotvec_.norm(); }

std::optional<CayleyLinearPath> CayleyLinearPath::from_rotation(const Eigen::Matrix3d& rotation) {
  return from_axis_angle(axis_angle_from_rotation(rotation));
}

std::optional<CayleyLinearPath> CayleyLinearPath::from_axis_angle(const AxisAngle& axis_angle) {
  const std::optional<Eigen::Vector3d> b = gibbs_from_axis_angle(axis_angle);
  if (!b) return std::nullopt;
  return CayleyLinearPath(*b);
}

Eigen::Matrix3d CayleyLinearPath::at(double t) const { return rotation_from_gibbs(t * gibbs_); }

double CayleyLinearPath::angle_at(double t) const { return 2.0 * std::atan(t * gibbs_.norm()); }

}  // namespace rotviz::core
