#include "core/axis_angle.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include "core/cayley.hpp"
#include "core/tolerance.hpp"

namespace rotviz::core {
namespace {

/// The first component with magnitude above tol::canonical_sign_component is made positive.
Eigen::Vector3d canonical_sign(const Eigen::Vector3d& w) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(w(i)) > tol::canonical_sign_component) return w(i) > 0.0 ? w : Eigen::Vector3d(-w);
  }
  return w;  // unreachable for a unit vector
}

}  // namespace

AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& rotation) {
  const Eigen::Vector3d two_sin_axis = vee(rotation - rotation.transpose());  // 2 sinφ ω
  const double two_sin = two_sin_axis.norm();
  const double cos_phi = 0.5 * (rotation.trace() - 1.0);
  AxisAngle out;
  out.angle_rad = std::atan2(0.5 * two_sin, cos_phi);
  if (out.angle_rad <= tol::zero_angle_rad) return out;
  if (cos_phi >= 0.0) {
    out.axis = two_sin_axis / two_sin;
    return out;
  }
  // φ > π/2: the symmetric part 2(1 − cosφ) ωωᵀ is well conditioned, the skew part is not.
  Eigen::Matrix3d sym = rotation + rotation.transpose();
  sym.diagonal().array() -= 2.0 * cos_phi;
  Eigen::Index j = 0;
  sym.diagonal().maxCoeff(&j);
  Eigen::Vector3d w = sym.col(j).normalized();
  if (std::numbers::pi - out.angle_rad > tol::half_turn_rad) {
    if (w.dot(two_sin_axis) < 0.0) w = -w;
  } else {
    w = canonical_sign(w);
    out.axis_sign_ambiguous = true;
  }
  out.axis = w;
  return out;
}

Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& unit_axis, double angle_rad) {
  const Eigen::Matrix3d w = hat(unit_axis);
  const double s_half = std::sin(0.5 * angle_rad);
  return Eigen::Matrix3d::Identity() + std::sin(angle_rad) * w + (2.0 * s_half * s_half) * (w * w);
}

std::optional<Eigen::Matrix3d> rotation_from_axis_angle_cayley(const Eigen::Vector3d& unit_axis,
                                                                double angle_rad) {
  const double c_half = std::cos(0.5 * angle_rad);
  if (std::abs(c_half) <= tol::half_turn_cos_half_angle) return std::nullopt;
  const Eigen::Matrix3d b = (std::sin(0.5 * angle_rad) / c_half) * hat(unit_axis);
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  return Eigen::Matrix3d((identity - b).inverse() * (identity + b));
}

Eigen::Matrix3d rotation_from_rotvec(const Eigen::Vector3d& rotvec_rad) {
  const double angle = rotvec_rad.stableNorm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return rotation_from_axis_angle(rotvec_rad / angle, angle);
}

std::optional<Eigen::Vector3d> gibbs_from_axis_angle(const AxisAngle& axis_angle) {
  if (!axis_angle.axis) return Eigen::Vector3d::Zero();
  if (axis_angle.axis_sign_ambiguous) return std::nullopt;
  return Eigen::Vector3d(std::tan(0.5 * axis_angle.angle_rad) * *axis_angle.axis);
}

}  // namespace rotviz::core
