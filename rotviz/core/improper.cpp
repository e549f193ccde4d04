// SPDX-License-Identifier: MIT
#include "rotviz/core/improper.hpp"

#include <numbers>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::core {

const char* to_string(ImproperKind kind) {
  switch (kind) {
    case ImproperKind::plane_reflection: return "plane_reflection";
    case ImproperKind::point_inversion: return "point_inversion";
    case ImproperKind::rotoreflection: return "rotoreflection";
  }
  return "rotoreflection";
}

ImproperOrthogonal improper_orthogonal(const Eigen::Matrix3d& a, double entry_error) {
  const AxisAngle r = axis_angle_from_rotation(-a, entry_error);
  ImproperOrthogonal out;
  if (!r.axis) {
    out.kind = ImproperKind::point_inversion;  // −A = I
    out.angle_rad = std::numbers::pi;
  } else if (r.axis_sign_ambiguous) {
    out.kind = ImproperKind::plane_reflection;  // −A = 2nnᵀ − I, A = I − 2nnᵀ
    out.axis = r.axis;
    out.angle_rad = 0.0;
  } else {
    out.kind = ImproperKind::rotoreflection;
    out.axis = -*r.axis;
    // π − ψ from the halves of ψ (axis_angle.hpp), which keep π − ψ's digits near π.
    out.angle_rad = 2.0 * std::atan2(r.cos_half, r.sin_half);
  }
  return out;
}

Eigen::Matrix3d rotoreflection(const Eigen::Vector3d& unit_axis, double angle_rad) {
  return rotation_from_axis_angle(unit_axis, angle_rad) *
         (Eigen::Matrix3d::Identity() - 2.0 * unit_axis * unit_axis.transpose());
}

}  // namespace rotviz::core
