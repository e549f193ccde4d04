// SPDX-License-Identifier: MIT
#include "rotviz/core/exact_trig.hpp"

#include <cmath>
#include <numbers>

namespace rotviz::core {

double quarter_turns_rad(double k) { return k * (0.5 * std::numbers::pi); }

SinCos sin_cos(double angle_rad) {
  const double k = std::nearbyint(angle_rad / (0.5 * std::numbers::pi));
  if (std::abs(k) <= 1048576.0 && angle_rad == quarter_turns_rad(k)) {
    switch (static_cast<int>(std::fmod(std::abs(k), 4.0))) {  // the quarter, counted from 0
      case 0: return {0.0, 1.0, 0.0};
      case 1: return {k > 0 ? 1.0 : -1.0, 0.0, 1.0};
      case 2: return {0.0, -1.0, 2.0};
      default: return {k > 0 ? -1.0 : 1.0, 0.0, 1.0};
    }
  }
  const double s_half = std::sin(0.5 * angle_rad);
  return {std::sin(angle_rad), std::cos(angle_rad), 2.0 * s_half * s_half};
}

}  // namespace rotviz::core
