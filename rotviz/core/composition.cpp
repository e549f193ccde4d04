// SPDX-License-Identifier: MIT
#include "rotviz/core/composition.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

GibbsComposition compose_gibbs(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  const double dot = b1.dot(b2);
  const double denominator = 1.0 - dot;
  if (!(std::abs(denominator) > 4.0 * tol::rounding * (1.0 + std::abs(dot)))) {
    return {std::nullopt, "1 − b₁·b₂ = 0: the product is a half turn, whose tan(φ/2) is infinite"};
  }
  return {Eigen::Vector3d((b1 + b2 + b2.cross(b1)) / denominator), nullptr};
}

GibbsComposition compose_gibbs(const std::vector<std::optional<Eigen::Vector3d>>& factors_in_order) {
  GibbsComposition out{Eigen::Vector3d::Zero(), nullptr};
  for (const std::optional<Eigen::Vector3d>& b : factors_in_order) {
    if (!b) return {std::nullopt, "a factor has no Gibbs vector (a half turn or not a rotation)"};
    out = compose_gibbs(*out.gibbs, *b);
    if (!out.gibbs) return out;
  }
  return out;
}

Eigen::Matrix3d compose_matrices(const std::vector<Eigen::Matrix3d>& factors_in_order) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  for (const Eigen::Matrix3d& f : factors_in_order) a = f * a;
  return a;
}

}  // namespace rotviz::core
