// SPDX-License-Identifier: MIT
#include "rotviz/core/cayley.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/so3.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

Eigen::Matrix3d hat(const Eigen::Vector3d& b) {
  Eigen::Matrix3d m;
  m << 0.0, -b.z(), b.y(),
       b.z(), 0.0, -b.x(),
       -b.y(), b.x(), 0.0;
  return m;
}

Eigen::Vector3d vee(const Eigen::Matrix3d& skew_b) {
  return {skew_b(2, 1), skew_b(0, 2), skew_b(1, 0)};
}

CayleyResult cayley_from_orthogonal(const Eigen::Matrix3d& orthogonal_a) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  if (determinant(orthogonal_a) < 0.0) {
    return {std::nullopt,
            "det = -1: every orthogonal matrix with det -1 has eigenvalue -1, so A + I is singular"};
  }
  const Eigen::Matrix3d a_plus_i = orthogonal_a + identity;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a_plus_i, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();  // descending
  if (sigma(2) <= tol::cayley_singular_ratio * sigma(0)) {
    return {std::nullopt,
            "φ = π: eigenvalue -1 is repeated, so A + I is singular (tan(φ/2) is infinite)"};
  }
  // (A + I)⁻¹ = V Σ⁻¹ Uᵀ from the SVD, not Eigen's 3×3 cofactor inverse: near φ = π,
  // det(A + I) = 4(1 + cosφ) ≈ 2(π − φ)² falls below the rounding of the entries (at
  // π − 1e-9 it is 2e-18) and the cofactor inverse is garbage, while the SVD route keeps the
  // relative error near cond · ε = 2ε/(π − φ).
  const Eigen::Matrix3d inverse =
      svd.matrixV() * sigma.cwiseInverse().asDiagonal() * svd.matrixU().transpose();
  return {Eigen::Matrix3d((orthogonal_a - identity) * inverse), nullptr};
}

Eigen::Matrix3d rotation_from_cayley_eq4(const Eigen::Matrix3d& skew_b) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  return (identity - skew_b).inverse() * (identity + skew_b);
}

Eigen::Matrix3d rotation_from_cayley_other_order(const Eigen::Matrix3d& skew_b) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  return (identity + skew_b) * (identity - skew_b).inverse();
}

Eigen::Matrix3d rotation_from_gibbs(const Eigen::Vector3d& b) {
  // With b = n u (|u| = 1): 2/(1 + n²)(n û + n² û²), written so that no n² is ever formed, and u
  // found by scaling before normalising: |b| up to and beyond DBL_MAX (n = inf is a half turn
  // about u) and subnormal b keep their direction.
  const double n = scaled_norm(b);
  if (n == 0.0) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d uh = hat(unit_direction(b));
  const double inv_n = 1.0 / n;
  // n < 1: 2n/(1 + n²) and 2n²/(1 + n²), since 1/n overflows for subnormal n; n ≥ 1: the forms
  // in 1/n, since n² overflows beyond 1e154.
  const double first = n < 1.0 ? 2.0 * n / (1.0 + n * n) : 2.0 / (n + inv_n);
  const double second = n < 1.0 ? 2.0 * n * n / (1.0 + n * n) : 2.0 / (1.0 + inv_n * inv_n);
  return Eigen::Matrix3d::Identity() + first * uh + second * (uh * uh);
}

}  // namespace rotviz::core
