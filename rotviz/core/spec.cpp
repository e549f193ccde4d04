// SPDX-License-Identifier: MIT
#include "rotviz/core/spec.hpp"

#include <cmath>
#include <type_traits>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/euler.hpp"
#include "rotviz/core/exact_trig.hpp"
#include "rotviz/core/quaternion.hpp"
#include "rotviz/core/scaled_norm.hpp"

namespace rotviz::core {
namespace {

template <class... Values>
void require_finite(const Values&... values) {
  if (!(std::isfinite(values) && ...)) throw InvalidInput("value is not finite");
}

void require_finite_vector(const Eigen::Vector3d& v) { require_finite(v.x(), v.y(), v.z()); }

Eigen::Matrix3d matrix_of(const MatrixSpec& s) {
  for (const double v : s.row_major) require_finite(v);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = s.row_major[static_cast<std::size_t>(i)];
  return a;
}

Eigen::Matrix3d matrix_of(const AxisAngleSpec& s) {
  require_finite_vector(s.axis);
  require_finite(s.angle_rad);
  if (s.axis.isZero(0.0)) throw InvalidInput("axis is the zero vector");
  return rotation_from_axis_angle(unit_direction(s.axis), s.angle_rad);  // scaled: 1e308, subnormal
}

Eigen::Matrix3d matrix_of(const GibbsSpec& s) {
  require_finite_vector(s.b);
  return rotation_from_gibbs(s.b);
}

Eigen::Matrix3d matrix_of(const QuaternionSpec& s) {
  require_finite(s.w, s.x, s.y, s.z);
  if (s.w == 0.0 && s.x == 0.0 && s.y == 0.0 && s.z == 0.0) throw InvalidInput("quaternion is zero");
  return rotation_from_nonzero_quaternion({s.w, s.x, s.y, s.z});
}

Eigen::Matrix3d matrix_of(const RotvecSpec& s) {
  require_finite_vector(s.rotvec_rad);
  return rotation_from_rotvec(s.rotvec_rad);
}

Eigen::Matrix3d matrix_of(const EulerSpec& s) {
  const EulerOrderParse parsed = parse_euler_order(s.order);
  if (!parsed.order) throw InvalidInput(parsed.reason);
  require_finite(s.angles_rad[0], s.angles_rad[1], s.angles_rad[2]);
  return rotation_from_euler(*parsed.order, s.angles_rad);
}

/// (cos(φ/2), sin(φ/2) u) for a unit u, w ≥ 0.
Quaternion half_angle_quaternion(const Eigen::Vector3d& unit_axis, double angle_rad) {
  const SinCos t = sin_cos_of_half(angle_rad);  // exact at quarter turns: 180° gives w = 0, 90° w = |v|
  const double sign = t.cos < 0.0 ? -1.0 : 1.0;
  const Eigen::Vector3d v = (sign * t.sin) * unit_axis;
  return {sign * t.cos, v.x(), v.y(), v.z()};
}

std::optional<Quaternion> quaternion_of(const MatrixSpec&) { return std::nullopt; }
std::optional<Quaternion> quaternion_of(const EulerSpec&) { return std::nullopt; }

std::optional<Quaternion> quaternion_of(const AxisAngleSpec& s) {
  return half_angle_quaternion(unit_direction(s.axis), s.angle_rad);
}

std::optional<Quaternion> quaternion_of(const RotvecSpec& s) {
  const double angle = scaled_norm(s.rotvec_rad);
  if (angle == 0.0) return Quaternion{};
  return half_angle_quaternion(unit_direction(s.rotvec_rad), angle);
}

std::optional<Quaternion> quaternion_of(const GibbsSpec& s) {
  // (1, b)/√(1 + |b|²) = (1/|b|, u)/√(1 + 1/|b|²) beyond |b| = 1, where |b|² may overflow.
  const double n = scaled_norm(s.b);
  if (n == 0.0) return Quaternion{};
  const Eigen::Vector3d u = unit_direction(s.b);
  const double w = n <= 1.0 ? 1.0 / std::sqrt(1.0 + n * n) : (1.0 / n) / std::sqrt(1.0 + (1.0 / n) * (1.0 / n));
  const Eigen::Vector3d v = n <= 1.0 ? Eigen::Vector3d(w * s.b) : Eigen::Vector3d(u / std::sqrt(1.0 + (1.0 / n) * (1.0 / n)));
  return Quaternion{w, v.x(), v.y(), v.z()};
}

std::optional<Quaternion> quaternion_of(const QuaternionSpec& s) {
  Eigen::Vector4d q(s.w, s.x, s.y, s.z);
  q /= q.cwiseAbs().maxCoeff();  // any magnitude
  q.normalize();
  if (q(0) < 0.0) q = -q;
  return Quaternion{q(0), q(1), q(2), q(3)};
}

}  // namespace

std::optional<Quaternion> quaternion_from_spec(const RotationSpec& spec) {
  return std::visit([](const auto& s) { return quaternion_of(s); }, spec);
}

Eigen::Matrix3d matrix_from_spec(const RotationSpec& spec) {
  return std::visit([](const auto& s) { return matrix_of(s); }, spec);
}

}  // namespace rotviz::core
