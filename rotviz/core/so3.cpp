// SPDX-License-Identifier: MIT
#include "rotviz/core/so3.hpp"

#include <Eigen/SVD>

#include <cmath>
#include <limits>

namespace rotviz::core {

double orthogonality_residual(const Eigen::Matrix3d& a) {
  return (a.transpose() * a - Eigen::Matrix3d::Identity()).norm();
}

double determinant(const Eigen::Matrix3d& a) {
  return a(0, 0) * (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) -
         a(0, 1) * (a(1, 0) * a(2, 2) - a(1, 2) * a(2, 0)) +
         a(0, 2) * (a(1, 0) * a(2, 1) - a(1, 1) * a(2, 0));
}

Classification classify(const Eigen::Matrix3d& a, const OrthogonalityTolerance& tol) {
  return classify(orthogonality_residual(a), determinant(a), tol);
}

Classification classify(double orthogonality_residual, double det, const OrthogonalityTolerance& tol) {
  // Written so that a NaN residual or determinant is not_orthogonal.
  if (!(orthogonality_residual <= tol.frobenius)) return Classification::not_orthogonal;
  if (std::abs(det - 1.0) <= tol.determinant) return Classification::rotation;
  if (std::abs(det + 1.0) <= tol.determinant) return Classification::reflection;
  return Classification::not_orthogonal;
}

const char* to_string(Classification c) {
  switch (c) {
    case Classification::rotation: return "rotation";
    case Classification::reflection: return "reflection";
    case Classification::not_orthogonal: return "not_orthogonal";
  }
  return "not_orthogonal";
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& a) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  Eigen::Vector3d d(1.0, 1.0, determinant(u * v.transpose()) < 0.0 ? -1.0 : 1.0);
  return u * d.asDiagonal() * v.transpose();
}

NearestRotation nearest_rotation_checked(const Eigen::Matrix3d& a) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  const bool flip = determinant(u * v.transpose()) < 0.0;
  NearestRotation out;
  out.singular_values = svd.singularValues();
  out.rotation = u * Eigen::Vector3d(1.0, 1.0, flip ? -1.0 : 1.0).asDiagonal() * v.transpose();
  const double s1 = out.singular_values(0), s2 = out.singular_values(1), s3 = out.singular_values(2);
  const double accuracy = 8.0 * tol::rounding * s1;
  out.sign_flipped = flip;
  const double gap = flip ? s2 - s3 : s2 + s3;
  out.accuracy = gap > 0.0 ? tol::rounding * s1 / gap : std::numeric_limits<double>::infinity();
  if (s1 == 0.0) {
    out.not_unique_reason = "A is the zero matrix: every rotation is equally near";
  } else if (s2 <= accuracy) {
    out.not_unique_reason =
        "A has rank one (σ₂ = σ₃ = 0): every rotation about its one direction is equally near";
  } else if (flip && s2 - s3 <= accuracy) {
    out.not_unique_reason =
        "det A < 0 and its two smallest singular values are equal (σ₂ = σ₃): the sign flip "
        "can fall on either, so a whole circle of rotations is equally near";
  }
  return out;
}

}  // namespace rotviz::core
