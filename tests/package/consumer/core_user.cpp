// SPDX-License-Identifier: MIT
// Uses the installed rotviz::core as the README shows: a quarter turn about z, analysed.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <rotviz/core/analysis.hpp>
#include <rotviz/core/axis_angle.hpp>
#include <rotviz/version.hpp>

int main() {
  const Eigen::Matrix3d a = rotviz::core::rotation_from_axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  const rotviz::core::RotationAnalysis r = rotviz::core::analyze(a);
  if (!r.angle_rad || !r.axis) return 1;
  const double deg = *r.angle_rad * 180.0 / std::numbers::pi;
  std::printf("rotviz %s: angle %.6f deg, axis %.3f %.3f %.3f\n", rotviz::kVersion, deg, (*r.axis)(0), (*r.axis)(1),
              (*r.axis)(2));
  return std::abs(deg - 90.0) < 1e-9 && std::abs((*r.axis)(2) - 1.0) < 1e-12 ? 0 : 1;
}
