// SPDX-License-Identifier: MIT
#include "rotviz/core/euler.hpp"

#include <cassert>
#include <cctype>
#include <cmath>

#include "rotviz/core/exact_trig.hpp"

namespace rotviz::core {
namespace {

std::string unknown(std::string_view order, const char* why) {
  std::string s = "unknown Euler order \"";
  s.append(order);
  s.append("\": ");
  s.append(why);
  return s;
}

}  // namespace

EulerOrderParse parse_euler_order(std::string_view order) {
  if (order.size() != 3) return {std::nullopt, unknown(order, "it must have exactly 3 letters")};
  EulerOrder out;
  int upper = 0;
  for (int i = 0; i < 3; ++i) {
    const char ch = order[static_cast<std::size_t>(i)];
    switch (ch) {
      case 'X': case 'x': out.axes[static_cast<std::size_t>(i)] = 0; break;
      case 'Y': case 'y': out.axes[static_cast<std::size_t>(i)] = 1; break;
      case 'Z': case 'z': out.axes[static_cast<std::size_t>(i)] = 2; break;
      default: return {std::nullopt, unknown(order, "letters must be X, Y or Z")};
    }
    if (std::isupper(static_cast<unsigned char>(ch))) ++upper;
  }
  if (upper != 0 && upper != 3) {
    return {std::nullopt,
            unknown(order, "mixes intrinsic (upper-case) and extrinsic (lower-case) axes")};
  }
  if (out.axes[0] == out.axes[1] || out.axes[1] == out.axes[2]) {
    return {std::nullopt, unknown(order, "two consecutive axes are equal")};
  }
  out.intrinsic = upper == 3;
  return {out, {}};
}

Eigen::Matrix3d elementary_rotation(int axis, double angle_rad) {
  assert(axis >= 0 && axis < 3);
  const SinCos t = sin_cos(angle_rad);  // quarter turns exact: ZYX:180,180,180 is I
  const double c = t.cos;
  const double s = t.sin;
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  const int i = (axis + 1) % 3;
  const int j = (axis + 2) % 3;
  r(i, i) = c;
  r(i, j) = -s;
  r(j, i) = s;
  r(j, j) = c;
  return r;
}

Eigen::Matrix3d rotation_from_euler(const EulerOrder& order, const std::array<double, 3>& angles_rad) {
  const Eigen::Matrix3d r1 = elementary_rotation(order.axes[0], angles_rad[0]);
  const Eigen::Matrix3d r2 = elementary_rotation(order.axes[1], angles_rad[1]);
  const Eigen::Matrix3d r3 = elementary_rotation(order.axes[2], angles_rad[2]);
  return order.intrinsic ? Eigen::Matrix3d(r1 * r2 * r3) : Eigen::Matrix3d(r3 * r2 * r1);
}

}  // namespace rotviz::core

namespace rotviz::core {

std::array<ElementaryTurn, 3> euler_turns_in_order(const EulerOrder& order, const std::array<double, 3>& angles_rad) {
  const ElementaryTurn t1{order.axes[0], angles_rad[0]};
  const ElementaryTurn t2{order.axes[1], angles_rad[1]};
  const ElementaryTurn t3{order.axes[2], angles_rad[2]};
  if (order.intrinsic) return {t3, t2, t1};
  return {t1, t2, t3};
}

}  // namespace rotviz::core
