// SPDX-License-Identifier: MIT
#pragma once
/// The built-in default: the reference rotation of shared/peers/REFERENCE.md — 100° about
/// ω = (0.3, 0.5, 0.81)/|…| — and the point v₀ = (1.0, 0.6, 0.3), a corner of the body.

#include <Eigen/Core>
#include <numbers>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::app {

inline Eigen::Matrix3d default_rotation() {
  return core::rotation_from_axis_angle(Eigen::Vector3d(0.3, 0.5, 0.81).normalized(), 100.0 * std::numbers::pi / 180.0);
}

inline Eigen::Vector3d default_point() { return {1.0, 0.6, 0.3}; }

}  // namespace rotviz::app
