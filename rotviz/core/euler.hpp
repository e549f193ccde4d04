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

/// One elementary rotation R_axis(angle) of a sequence.
struct ElementaryTurn {
  int axis = 0;  ///< 0 = x, 1 = y, 2 = z (a fixed axis of the frame)
  double angle_rad = 0.0;
};

/// The three elementary rotations of rotation_from_euler in the order they act on a vector
/// (rightmost factor of the product first), so A = R₃R₂R₁ with R₁ = result[0]:
/// intrinsic ABC (A = R_A(α)R_B(β)R_C(γ)): R_C(γ), then R_B(β), then R_A(α), each about the fixed
/// axis — the same A as turning about A by α, then the moved B by β, then the moved C by γ;
/// extrinsic abc (A = R_c(γ)R_b(β)R_a(α)): R_a(α), then R_b(β), then R_c(γ).
std::array<ElementaryTurn, 3> euler_turns_in_order(const EulerOrder& order, const std::array<double, 3>& angles_rad);

/// The rotation of angles (α, β, γ) in radians in the given order, by the convention above.
Eigen::Matrix3d rotation_from_euler(const EulerOrder& order, const std::array<double, 3>& angles_rad);

}  // namespace rotviz::core
