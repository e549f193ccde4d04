// SPDX-License-Identifier: MIT
#include "rotviz/core/spec.hpp"

#include <cmath>
#include <type_traits>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/euler.hpp"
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

}  // namespace

Eigen::Matrix3d matrix_from_spec(const RotationSpec& spec) {
  return std::visit([](const auto& s) { return matrix_of(s); }, spec);
}

}  // namespace rotviz::core
