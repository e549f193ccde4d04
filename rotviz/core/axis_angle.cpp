// SPDX-License-Identifier: MIT
#include "rotviz/core/axis_angle.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include "rotviz/core/cayley.hpp"
#include "rotviz/core/tolerance.hpp"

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
  // Entries are read directly (column-major, a(r, c) = m[r + 3c]): no 3×3 temporaries for
  // A ± Aᵀ. The axis is formed before atan2 so that little is live across that call; the two
  // rare ends of [0, π] are then fixed up from φ.
  const double* const m = rotation.data();
  const double vx = m[5] - m[7];  // (vx, vy, vz) = vee(A − Aᵀ) = 2 sinφ ω
  const double vy = m[6] - m[2];
  const double vz = m[1] - m[3];
  const double two_sin = std::sqrt(vx * vx + vy * vy + vz * vz);
  const double cos_phi = 0.5 * ((m[0] + (m[4] + m[8])) - 1.0);  // Eigen's trace() order
  AxisAngle out;
  if (cos_phi >= 0.0) {  // φ ≤ π/2: ω = vee / |vee| (at vee = 0 this is NaN, dropped below)
    const double inv = 1.0 / two_sin;
    out.axis.emplace(vx * inv, vy * inv, vz * inv);
  } else {
    // φ > π/2: the symmetric part S = A + Aᵀ − 2cosφ I = 2(1 − cosφ) ωωᵀ is well conditioned,
    // the skew part is not. ω = ± column j of S (largest diagonal, first on ties), normalised.
    const double two_cos = 2.0 * cos_phi;
    const double s0 = (m[0] + m[0]) - two_cos;
    const double s1 = (m[4] + m[4]) - two_cos;
    const double s2 = (m[8] + m[8]) - two_cos;
    const double p01 = m[1] + m[3];
    const double p02 = m[2] + m[6];
    const double p12 = m[5] + m[7];
    double c0 = s0, c1 = p01, c2 = p02;  // column 0
    double d = s0;
    if (s1 > d) { c0 = p01; c1 = s1; c2 = p12; d = s1; }
    if (s2 > d) { c0 = p02; c1 = p12; c2 = s2; }
    // Sign from the skew part, ω · vee(A − Aᵀ) > 0 (replaced below at a half turn).
    const double inv = 1.0 / std::sqrt(c0 * c0 + c1 * c1 + c2 * c2);
    const double k = (c0 * vx + c1 * vy + c2 * vz) < 0.0 ? -inv : inv;
    out.axis.emplace(c0 * k, c1 * k, c2 * k);
  }
  out.angle_rad = std::atan2(0.5 * two_sin, cos_phi);
  if (out.angle_rad <= tol::zero_angle_rad) {
    out.axis.reset();  // no rotation, no axis
  } else if (std::numbers::pi - out.angle_rad <= tol::half_turn_rad) {
    // Half turn: the skew part's sign is rounding. canonical_sign(−w) = canonical_sign(w).
    out.axis = canonical_sign(*out.axis);
    out.axis_sign_ambiguous = true;
  }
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
