// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/spec.hpp — a rotation as a user gives it, and the matrix it denotes.
///
/// This is core's boundary: matrix_from_spec validates and throws InvalidInput with a short
/// lower-case reason. It does not parse strings or units (the app does) and does not check that a
/// MatrixSpec is a rotation: any finite matrix is a valid question for analyze().

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>
#include <variant>

#include "rotviz/core/invalid_input.hpp"
#include "rotviz/core/quaternion.hpp"

namespace rotviz::core {

/// 9 numbers, row-major: a₁₁ a₁₂ a₁₃ a₂₁ … a₃₃ (eq. (5)).
struct MatrixSpec {
  std::array<double, 9> row_major{};
};
/// Axis (any non-zero length; normalised) and angle in radians: Rodrigues.
struct AxisAngleSpec {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double angle_rad = 0.0;
};
/// Gibbs vector b = tan(φ/2) ω (§4): Cayley's formula, eq. (4). Every finite b is a rotation.
struct GibbsSpec {
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
};
/// Quaternion w + xi + yj + zk, any non-zero length (normalised).
struct QuaternionSpec {
  double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};
/// Rotation vector φω in radians; zero is the identity.
struct RotvecSpec {
  Eigen::Vector3d rotvec_rad = Eigen::Vector3d::Zero();
};
/// Euler angles in radians in an order of euler.hpp ("XYZ" intrinsic, "zxz" extrinsic, …).
struct EulerSpec {
  std::string order = "XYZ";
  std::array<double, 3> angles_rad{};
};

using RotationSpec =
    std::variant<MatrixSpec, AxisAngleSpec, GibbsSpec, QuaternionSpec, RotvecSpec, EulerSpec>;

/// The matrix a spec denotes. Throws InvalidInput with one of:
///   "value is not finite"         (any NaN or ±Inf number, in any spec)
///   "axis is the zero vector"     (AxisAngleSpec)
///   "quaternion is zero"          (QuaternionSpec)
///   "unknown Euler order \"…\": …" (EulerSpec, reason from parse_euler_order)
Eigen::Matrix3d matrix_from_spec(const RotationSpec& spec);

/// The unit quaternion (cos(φ/2), sin(φ/2) ω) with w ≥ 0 straight from the spec's own half-angle,
/// where it has one: axis and angle, rotation vector (sin and cos of φ/2, exact at quarter turns,
/// exact_trig.hpp), Gibbs vector (∝ (1, b)) and quaternion (normalised). Near a half turn w and
/// b = v/w then keep their relative accuracy, which A's entries have lost (their rounding is
/// absolute: from A, b is known only to ε/(π − φ) relative). nullopt for a matrix and for Euler
/// angles, which give only A. Requires a spec that matrix_from_spec accepts.
std::optional<Quaternion> quaternion_from_spec(const RotationSpec& spec);

}  // namespace rotviz::core
