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

SinCos sin_cos_of_half(double angle_rad) {
  const double k = std::nearbyint(angle_rad / (0.5 * std::numbers::pi));
  if (std::abs(k) <= 1048576.0 && angle_rad == quarter_turns_rad(k)) {
    constexpr double r = 0.5 * std::numbers::sqrt2;  // √½
    static constexpr double kSin[8] = {0.0, r, 1.0, r, 0.0, -r, -1.0, -r};
    static constexpr double kCos[8] = {1.0, r, 0.0, -r, -1.0, -r, 0.0, r};
    const int m = static_cast<int>(std::fmod(std::fmod(k, 8.0) + 8.0, 8.0));  // φ/2 = m·45° (mod 360°)
    return {kSin[m], kCos[m], 1.0 - kCos[m]};
  }
  return sin_cos(0.5 * angle_rad);
}

}  // namespace rotviz::core
