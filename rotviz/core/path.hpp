// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/path.hpp — paths A(t), t ∈ [0, 1], from I (t = 0) to a rotation A (t = 1).
///
/// Two paths, both reaching A at t = 1, turning about the same fixed axis ω at different rates:
///   - geodesic: A(t) = Rodrigues(ω, tφ); angle at t is tφ (constant rate);
///   - Cayley-linear: A(t) = Cayley(t b) with b = tan(φ/2) ω; angle at t is 2·atan(t tan(φ/2)).
///     It does not exist at φ = π (b is infinite).
/// At a half turn the geodesic turns about the canonical ω of axis_angle.hpp (−ω is the other,
/// equally short, path).

#include <Eigen/Core>

#include <optional>

#include "rotviz/core/axis_angle.hpp"

namespace rotviz::core {

class GeodesicPath {
 public:
  /// Requires A to be a rotation. Stores r = φω; without an axis (φ = 0 within the data's accuracy, axis_angle.hpp)
  /// r = vee(A − Aᵀ)/2 = sinφ ω, equal to φω to O(φ³).
  explicit GeodesicPath(const Eigen::Matrix3d& rotation);
  GeodesicPath(const Eigen::Matrix3d& rotation, const AxisAngle& axis_angle);

  /// Rodrigues(ω, tφ) = rotation_from_rotvec(t r). at(0) = I, at(1) = A up to rounding.
  Eigen::Matrix3d at(double t) const;
  /// tφ.
  double angle_at(double t) const;
  /// r = φω (radians).
  const Eigen::Vector3d& rotvec() const { return rotvec_; }

 private:
  Eigen::Vector3d rotvec_;
};

class CayleyLinearPath {
 public:
  /// nullopt at a half turn (gibbs_from_axis_angle is nullopt). Requires A to be a rotation.
  static std::optional<CayleyLinearPath> from_rotation(const Eigen::Matrix3d& rotation);
  static std::optional<CayleyLinearPath> from_axis_angle(const AxisAngle& axis_angle);
  /// Any b: the path to rotation_from_gibbs(b).
  explicit CayleyLinearPath(const Eigen::Vector3d& gibbs) : gibbs_(gibbs) {}

  /// rotation_from_gibbs(t b).
  Eigen::Matrix3d at(double t) const;
  /// 2·atan(t |b|) = 2·atan(t tan(φ/2)).
  double angle_at(double t) const;
  const Eigen::Vector3d& gibbs() const { return gibbs_; }

 private:
  Eigen::Vector3d gibbs_;
};

}  // namespace rotviz::core
