// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/scaled_norm.hpp — lengths and directions of vectors of any finite magnitude.
///
/// The plain sqrt(Σ x²) overflows for components beyond ~1e154 and loses digits below ~1e-154
/// (the squares leave the normal range; for subnormal components every digit goes). Dividing by
/// the largest |component| first keeps every digit at every magnitude, from subnormal to DBL_MAX.

#include <Eigen/Core>

#include <cmath>

namespace rotviz::core {

/// |v| for any finite v. Overflows (to +inf) only where |v| itself exceeds DBL_MAX.
/// Where Σ x² stays well inside the normal range the plain route is exact to rounding too, and
/// cheaper (this is on analyze()'s hot path): only outside it is the vector scaled.
inline constexpr double kPlainSquaredMin = 1e-290, kPlainSquaredMax = 1e290;

template <int N>
double scaled_norm(const Eigen::Matrix<double, N, 1>& v) {
  const double n2 = v.squaredNorm();
  if (n2 >= kPlainSquaredMin && n2 <= kPlainSquaredMax) return std::sqrt(n2);
  const double m = v.cwiseAbs().maxCoeff();
  if (m == 0.0 || !std::isfinite(m)) return m;
  return m * (v / m).norm();
}

/// v/|v| for any finite non-zero v: exact to rounding at 1e308 and for subnormal components.
template <int N>
Eigen::Matrix<double, N, 1> unit_direction(const Eigen::Matrix<double, N, 1>& v) {
  const double n2 = v.squaredNorm();
  if (n2 >= kPlainSquaredMin && n2 <= kPlainSquaredMax) return v / std::sqrt(n2);
  const Eigen::Matrix<double, N, 1> scaled = v / v.cwiseAbs().maxCoeff();
  return scaled / scaled.norm();
}

}  // namespace rotviz::core
