// SPDX-License-Identifier: MIT
#include "rotviz/core/axis_angle.hpp"

#include <Eigen/LU>

#include <cmath>
#include <numbers>

#include "rotviz/core/cayley.hpp"
#include "rotviz/core/exact_trig.hpp"
#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {
namespace {

/// The first component with magnitude above `zero` is made positive.
Eigen::Vector3d canonical_sign(const Eigen::Vector3d& w, double zero) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(w(i)) > zero) return w(i) > 0.0 ? w : Eigen::Vector3d(-w);
  }
  return w;  // unreachable for a unit vector
}

}  // namespace

AxisAngle axis_angle_from_rotation(const Eigen::Matrix3d& rotation, double entry_error) {
  // Entries are read directly (column-major, a(r, c) = m[r + 3c]): no 3×3 temporaries for A ± Aᵀ.
  const double* const m = rotation.data();
  const Eigen::Vector3d vee(m[5] - m[7], m[6] - m[2], m[1] - m[3]);  // = 2 sinφ ω
  const double cos_phi = 0.5 * ((m[0] + (m[4] + m[8])) - 1.0);      // Eigen's trace() order
  AxisAngle out;
  if (cos_phi >= 0.0) {
    // φ ≤ π/2: ω = vee / |vee|. Each vee component is the difference of two entries, each exact
    // to half an ulp of itself (tolerance.hpp): a relative uncertainty, so tiny angles keep ω.
    const Eigen::Vector3d pair_size(std::abs(m[5]) + std::abs(m[7]), std::abs(m[6]) + std::abs(m[2]),
                                    std::abs(m[1]) + std::abs(m[3]));
    out.skew_uncertainty = tol::rounding * scaled_norm(pair_size) + entry_error;
    const double two_sin = scaled_norm(vee);
    if (!(two_sin > out.skew_uncertainty)) return out;  // φ = 0 within the data's accuracy
    out.axis = unit_direction(vee);
    out.axis_uncertainty_rad = out.skew_uncertainty / two_sin;
    // (cos(φ/2), sin(φ/2)) ∝ (1 + cosφ, sinφ): both well conditioned here.
    const double s = 0.5 * two_sin;
    const double h = std::sqrt((1.0 + cos_phi) * (1.0 + cos_phi) + s * s);  // 1 + cosφ ∈ [1, 2]: no hypot needed
    out.cos_half = (1.0 + cos_phi) / h;
    out.sin_half = s / h;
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
    Eigen::Vector3d column(s0, p01, p02);
    double d = s0;
    if (s1 > d) { column = {p01, s1, p12}; d = s1; }
    if (s2 > d) column = {p02, p12, s2};
    const Eigen::Vector3d u = column / column.norm();  // |column| ≈ 2(1 − cosφ)|ω| ∈ (2, 4]
    const double max_entry = rotation.cwiseAbs().maxCoeff();
    out.skew_uncertainty = tol::half_turn_skew_rounding * max_entry + entry_error;
    out.axis_uncertainty_rad = (tol::half_turn_skew_rounding * max_entry + entry_error) / (1.0 - cos_phi);
    const double projection = u.dot(vee);  // ±2 sinφ
    if (!(std::abs(projection) > out.skew_uncertainty)) {
      // Half turn within the data's accuracy: the sign of ω cannot be read from A.
      // canonical_sign(−u) = canonical_sign(u).
      out.axis = canonical_sign(u, tol::canonical_sign_component + entry_error);
      out.axis_sign_ambiguous = true;
      out.sin_half = 1.0;
      out.cos_half = 0.0;
      out.angle_rad = std::numbers::pi;
      return out;
    }
    out.axis = projection < 0.0 ? Eigen::Vector3d(-u) : u;
    // (cos(φ/2), sin(φ/2)) ∝ (sinφ, 1 − cosφ): both well conditioned here.
    const double s = 0.5 * std::abs(projection);
    const double h = std::sqrt(s * s + (1.0 - cos_phi) * (1.0 - cos_phi));  // 1 − cosφ ∈ (1, 2]
    out.cos_half = s / h;
    out.sin_half = (1.0 - cos_phi) / h;
  }
  out.angle_rad = 2.0 * std::atan2(out.sin_half, out.cos_half);
  return out;
}

Eigen::Vector3d canonical_half_turn_axis(const Eigen::Vector3d& unit_axis, double entry_error) {
  return canonical_sign(unit_axis, tol::canonical_sign_component + entry_error);
}

Eigen::Matrix3d rotation_from_axis_angle(const Eigen::Vector3d& unit_axis, double angle_rad) {
  const Eigen::Matrix3d w = hat(unit_axis);
  const SinCos t = sin_cos(angle_rad);  // quarter turns exact: 360° is I, 180° is 2ωωᵀ − I
  return Eigen::Matrix3d::Identity() + t.sin * w + t.one_minus_cos * (w * w);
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
  const double angle = scaled_norm(rotvec_rad);
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return rotation_from_axis_angle(unit_direction(rotvec_rad), angle);
}

std::optional<Eigen::Vector3d> gibbs_from_axis_angle(const AxisAngle& axis_angle) {
  if (!axis_angle.axis) return Eigen::Vector3d::Zero();
  if (axis_angle.axis_sign_ambiguous) return std::nullopt;
  const double t = axis_angle.sin_half > 0.0 ? axis_angle.sin_half / axis_angle.cos_half
                                             : std::tan(0.5 * axis_angle.angle_rad);
  return Eigen::Vector3d(t * *axis_angle.axis);
}

}  // namespace rotviz::core
