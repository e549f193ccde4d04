// SPDX-License-Identifier: MIT
#pragma once
/// tests/core/test_support.hpp — seeded random rotations and the named hard cases.
///
/// References are built with Eigen's Geometry module (AngleAxisd, Quaterniond), never with the
/// core function under test, so that a test compares two independent routes.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace rotviz::core::testing_support {

inline constexpr double kPi = std::numbers::pi;
/// Random cases per seeded test: enough to hit every branch of the extraction many times, few
/// enough that the Debug suite stays well under a second or two.
inline constexpr int kRandomCases = 2000;

inline std::mt19937_64 seeded_rng(std::uint64_t salt = 0) { return std::mt19937_64(0x5eed'0115ULL + salt); }

inline Eigen::Vector3d random_unit_vector(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v;
  do {
    v = {n(rng), n(rng), n(rng)};
  } while (v.norm() < 1e-3);
  return v.normalized();
}

/// φ uniform in [lo, hi].
inline double random_angle(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Reference rotation by Eigen (right-handed, about unit ω by φ).
inline Eigen::Matrix3d reference_rotation(const Eigen::Vector3d& unit_axis, double angle_rad) {
  return Eigen::AngleAxisd(angle_rad, unit_axis).toRotationMatrix();
}

/// Uniformly distributed rotation (random unit quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

/// Coordinate axes (both signs) and diagonals: where half turns and canonical signs are hardest.
inline std::vector<Eigen::Vector3d> hard_axes() {
  const double s2 = 1.0 / std::sqrt(2.0);
  const double s3 = 1.0 / std::sqrt(3.0);
  return {
      {1, 0, 0},      {0, 1, 0},      {0, 0, 1},        {-1, 0, 0},      {0, -1, 0},
      {0, 0, -1},     {s2, s2, 0},    {s2, -s2, 0},     {0, -s2, s2},    {-s2, 0, s2},
      {s3, s3, s3},   {-s3, s3, s3},  {s3, -s3, s3},    {s3, s3, -s3},   {-s3, -s3, -s3},
  };
}

/// Exact half turn A = 2ωωᵀ − I (no sin(π) rounding at all).
inline Eigen::Matrix3d exact_half_turn(const Eigen::Vector3d& unit_axis) {
  return 2.0 * unit_axis * unit_axis.transpose() - Eigen::Matrix3d::Identity();
}

/// −ω where the canonical sign (first component above rounding, tol::canonical_sign_component, positive) would flip ω.
inline Eigen::Vector3d canonical(const Eigen::Vector3d& w) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(w(i)) > 1e-15) return w(i) > 0 ? w : Eigen::Vector3d(-w);
  }
  return w;
}

/// Uniform noise in [−amplitude, amplitude] on every entry.
inline Eigen::Matrix3d with_noise(const Eigen::Matrix3d& a, double amplitude, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  Eigen::Matrix3d e;
  for (int i = 0; i < 9; ++i) e(i / 3, i % 3) = u(rng);
  return a + e;
}

}  // namespace rotviz::core::testing_support
