// SPDX-License-Identifier: MIT
#pragma once
/// The command-line forms of a rotation, shared by `analyze`, `render` and `animate`:
///   --matrix "9 numbers, row-major"   --axis x,y,z --angle 30deg   --gibbs b1,b2,b3
///   --quaternion w,x,y,z              --rotvec x,y,z (|r| is the angle; each with a unit)
///   --euler ZYX:30,20,10  (upper case intrinsic, lower case extrinsic)
/// A plain angle is degrees; `deg`, `°` and `rad` suffixes are accepted.

#include <optional>
#include <string>

#include "rotviz/core/spec.hpp"

namespace CLI {
class App;
}

namespace rotviz::app {

struct RotationFlags {
  std::optional<std::string> matrix, axis, angle, gibbs, quaternion, rotvec, euler;
};

void add_rotation_flags(CLI::App& command, RotationFlags& flags);

/// The flag that carries the given rotation, for messages ("--axis" for the pair).
std::string rotation_flag_name(const RotationFlags& flags);

/// The rotation the flags give, or nullopt when none was given. Throws UsageError naming the
/// flag for malformed values, for two forms at once, and for --axis without --angle.
std::optional<core::RotationSpec> rotation_spec_from_flags(const RotationFlags& flags);

/// The matrix of that rotation (core::matrix_from_spec), with core's validation errors (a zero
/// axis, a zero quaternion…) reported against the flag that gave the value.
std::optional<Eigen::Matrix3d> rotation_matrix_from_flags(const RotationFlags& flags);

/// --nearest-rotation (analyze, render, animate): the rotation nearest to `a` in the Frobenius
/// norm (core::nearest_rotation_checked, by SVD); a UsageError naming the flag when it is not
/// unique (σ₃ of A is repeated or zero).
Eigen::Matrix3d nearest_rotation_for_flag(const Eigen::Matrix3d& a);

}  // namespace rotviz::app
