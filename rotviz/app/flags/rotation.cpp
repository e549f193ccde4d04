// SPDX-License-Identifier: MIT
#include "rotviz/app/flags/rotation.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/base/number_parsing.hpp"
#include "rotviz/core/invalid_input.hpp"
#include "rotviz/core/so3.hpp"

namespace rotviz::app {
namespace {

Eigen::Vector3d vector3(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

std::string rotation_flag_name(const RotationFlags& f) {
  if (f.matrix) return "--matrix";
  if (f.axis || f.angle) return f.axis ? "--axis" : "--angle";
  if (f.gibbs) return "--gibbs";
  if (f.quaternion) return "--quaternion";
  if (f.rotvec) return "--rotvec";
  return "--euler";
}

namespace {

core::EulerSpec parse_euler(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) {
    throw UsageError("--euler: expected ORDER:a,b,c such as ZYX:30,20,10, got \"" + text + "\"");
  }
  const auto angles = parse_reduced_angles_rad(std::string_view(text).substr(colon + 1), 3, "--euler");
  return core::EulerSpec{text.substr(0, colon), {angles[0], angles[1], angles[2]}};
}

}  // namespace

void add_rotation_flags(CLI::App& command, RotationFlags& flags) {
  command.add_option("--matrix", flags.matrix, "rotation matrix, 9 numbers row-major (\"0,-1,0; 1,0,0; 0,0,1\")")
      ->group("Rotation");
  command.add_option("--axis", flags.axis, "rotation axis x,y,z (any length but zero); needs --angle")->group("Rotation");
  command.add_option("--angle", flags.angle, "rotation angle about --axis: 30, 30deg, 30° or 0.52rad. Degrees are reduced modulo 360° exactly, on "
                  "the digits as written, before they become radians: 360 is the identity, 359.99999999999 is −1e-11°, "
                  "multiples of 90° are exact (also in --euler)")->group("Rotation");
  command.add_option("--gibbs", flags.gibbs, "Gibbs vector b = tan(φ/2) ω, 3 numbers")->group("Rotation");
  command.add_option("--quaternion", flags.quaternion, "quaternion w,x,y,z (non-zero; normalised)")->group("Rotation");
  command.add_option("--rotvec", flags.rotvec, "rotation vector φω, 3 angles (plain numbers are degrees; a vector, so not reduced modulo 360°)")
      ->group("Rotation");
  command.add_option("--euler", flags.euler, "Euler angles ORDER:a,b,c, e.g. ZYX:30,20,10 (upper case intrinsic)")
      ->group("Rotation");
}

std::optional<core::RotationSpec> rotation_spec_from_flags(const RotationFlags& f) {
  std::vector<std::string> given;
  if (f.matrix) given.push_back("--matrix");
  if (f.axis || f.angle) given.push_back("--axis/--angle");
  if (f.gibbs) given.push_back("--gibbs");
  if (f.quaternion) given.push_back("--quaternion");
  if (f.rotvec) given.push_back("--rotvec");
  if (f.euler) given.push_back("--euler");
  if (given.empty()) return std::nullopt;
  if (given.size() > 1) {
    throw UsageError(given[0] + " and " + given[1] + " both give the rotation; give only one");
  }
  if (f.matrix) {
    const auto m = parse_numbers(*f.matrix, 9, "--matrix");
    core::MatrixSpec spec;
    std::copy(m.begin(), m.end(), spec.row_major.begin());
    return spec;
  }
  if (f.axis || f.angle) {
    if (!f.angle) throw UsageError("--axis: needs --angle (the rotation angle about the axis)");
    if (!f.axis) throw UsageError("--angle: needs --axis (the direction to rotate about)");
    return core::AxisAngleSpec{vector3(parse_numbers(*f.axis, 3, "--axis")), parse_reduced_angle_rad(*f.angle, "--angle")};
  }
  if (f.gibbs) return core::GibbsSpec{vector3(parse_numbers(*f.gibbs, 3, "--gibbs"))};
  if (f.quaternion) {
    const auto q = parse_numbers(*f.quaternion, 4, "--quaternion");
    return core::QuaternionSpec{q[0], q[1], q[2], q[3]};
  }
  if (f.rotvec) return core::RotvecSpec{vector3(parse_angles_rad(*f.rotvec, 3, "--rotvec"))};
  return parse_euler(*f.euler);
}

std::optional<Eigen::Matrix3d> rotation_matrix_from_flags(const RotationFlags& flags) {
  const auto spec = rotation_spec_from_flags(flags);
  if (!spec) return std::nullopt;
  try {
    return core::matrix_from_spec(*spec);
  } catch (const core::InvalidInput& e) {
    throw UsageError(rotation_flag_name(flags) + ": " + e.what());
  }
}

Eigen::Matrix3d nearest_rotation_for_flag(const Eigen::Matrix3d& a) {
  const core::NearestRotation n = core::nearest_rotation_checked(a);
  if (n.not_unique_reason) {
    throw UsageError(std::string("--nearest-rotation: the nearest rotation is not unique: ") + n.not_unique_reason);
  }
  return n.rotation;
}

}  // namespace rotviz::app
