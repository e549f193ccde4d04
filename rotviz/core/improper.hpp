// SPDX-License-Identifier: MIT
#pragma once
/// rotviz/core/improper.hpp — what an improper orthogonal matrix (det A = −1, notes §1's
/// "reflections") is. −A is a rotation R(ω, ψ), and A = −R(ω, ψ) = R(−ω, π − ψ)(I − 2ωωᵀ), so:
///   - ψ = π (A = I − 2nnᵀ): a reflection in the plane with normal n;
///   - ψ = 0 (A = −I): the point inversion;
///   - otherwise a rotoreflection A = R(ω', φ')(I − 2ω'ω'ᵀ), ω' = −ω, φ' = π − ψ ∈ (0, π):
///     a turn by φ' about ω' followed (or preceded: they commute) by the reflection in the plane
///     ⟂ ω'.
/// Cayley's formula never applies: −1 is an eigenvalue ((A + I)ω' = 0), so A + I is singular.

#include <Eigen/Core>

#include <optional>

namespace rotviz::core {

enum class ImproperKind { plane_reflection, point_inversion, rotoreflection };

/// "plane_reflection", "point_inversion" or "rotoreflection".
const char* to_string(ImproperKind kind);

struct ImproperOrthogonal {
  ImproperKind kind = ImproperKind::point_inversion;
  /// The normal n of the mirror plane (plane reflection, sign canonical as a half turn's axis)
  /// or the axis ω' of a rotoreflection; nullopt for the point inversion (every axis).
  std::optional<Eigen::Vector3d> axis;
  /// φ' of the rotoreflection, in [0, π]: 0 for a plane reflection, π for the point inversion.
  double angle_rad = 0.0;
};

/// The kind of A, by the rules above, at the data's accuracy (axis_angle.hpp on −A with
/// entry_error). Requires A orthogonal with det −1 (so3.hpp classify: reflection).
ImproperOrthogonal improper_orthogonal(const Eigen::Matrix3d& a, double entry_error = 0.0);

/// The matrix of a rotoreflection R(ω, φ)(I − 2ωωᵀ); |ω| = 1. For tests and for the inverse.
Eigen::Matrix3d rotoreflection(const Eigen::Vector3d& unit_axis, double angle_rad);

}  // namespace rotviz::core
