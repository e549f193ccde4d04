// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/euler.hpp — Euler angles (not in the notes), same convention as SciPy's
/// Rotation.from_euler:
///   - an order is 3 letters from {X, Y, Z}, no two consecutive equal: 6 Tait–Bryan orders
///     (XYZ, …) and 6 proper Euler orders (ZXZ, …), 12 in all;
///   - UPPER-case = intrinsic (about the moving axes): A = R_a1(α) R_a2(β) R_a3(γ);
///   - lower-case = extrinsic (about the fixed axes): A = R_a3(γ) R_a2(β) R_a1(α);
///   - mixing cases is invalid. Angles in radians; R_x, R_y, R_z are right-handed.

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace rotviz::core {

struct EulerOrder {
  std::array<int, 3> axes{};  ///< 0 = x, 1 = y, 2 = z
  bool intrinsic = true;
};

/// Either an order, or a reason ("unknown Euler order \"XXY\": two consecutive axes are equal").
struct EulerOrderParse {
  std::optional<EulerOrder> order;
  std::string reason;  ///< empty exactly when order holds a value
};

/// Validates an order string; the reason says what is wrong with it.
EulerOrderParse parse_euler_order(std::string_view order);

/// Right-handed rotation by angle_rad about coordinate axis 0 (x), 1 (y) or 2 (z):
/// e.g. R_z(θ) = [[cosθ, −sinθ, 0], [sinθ, cosθ, 0], [0, 0, 1]].
Eigen::Matrix3d elementary_rotation(int axis, double angle_rad);

/// The rotation of angles (α, β, γ) in radians in the given order, by the convention above.
Eigen::Matrix3d rotation_from_euler(const EulerOrder& order, const std::array<double, 3>& angles_rad);

}  // namespace rotviz::core
