// SPDX-License-Identifier: MIT
#include "rotviz/core/composition.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "rotviz/core/scaled_norm.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {
namespace {

/// Σ xᵢyᵢ over four products with the error of every product (fma) and of every addition
/// (TwoSum) carried along: as accurate as if computed in twice the precision, then rounded.
/// Also returns Σ|xᵢyᵢ|, the scale against which the sum may cancel.
struct Dot {
  double value, magnitude;
};
Dot dot4(const std::array<double, 4>& x, const std::array<double, 4>& y) {
  double sum = 0.0, error = 0.0, magnitude = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double p = x[i] * y[i];
    const double p_error = std::fma(x[i], y[i], -p);
    const double s = sum + p;
    const double z = s - sum;
    error += ((sum - (s - z)) + (p - z)) + p_error;
    sum = s;
    magnitude += std::abs(p);
  }
  return {sum + error, magnitude};
}

/// (w, v) = (wₖ, vₖ)(w, v): the scalar part, the three vector parts, and the scalar part's scale.
struct Step {
  double w;
  Eigen::Vector3d v;
  double w_magnitude;
};
Step multiply(double wk, const Eigen::Vector3d& vk, double w, const Eigen::Vector3d& v) {
  const Dot s = dot4({wk, -vk.x(), -vk.y(), -vk.z()}, {w, v.x(), v.y(), v.z()});
  const Dot x = dot4({wk, w, vk.y(), -vk.z()}, {v.x(), vk.x(), v.z(), v.y()});
  const Dot y = dot4({wk, w, vk.z(), -vk.x()}, {v.y(), vk.y(), v.x(), v.z()});
  const Dot z = dot4({wk, w, vk.x(), -vk.y()}, {v.z(), vk.z(), v.y(), v.x()});
  return {s.value, {x.value, y.value, z.value}, s.magnitude};
}

constexpr const char* kHalfTurn = "1 − b·bₙ = 0 at the last factor: the product is a half turn, whose tan(φ/2) is infinite";
constexpr const char* kHalfTurnOfTwo = "1 − b₁·b₂ = 0: the product is a half turn, whose tan(φ/2) is infinite";
constexpr const char* kNotRotation = "a factor is not a rotation, so the product has no Gibbs vector by the rule";

}  // namespace

GibbsComposition compose_gibbs(const Eigen::Vector3d& b1, const Eigen::Vector3d& b2) {
  return compose_gibbs(std::vector<CompositionFactor>{{b1, std::nullopt, 0.0}, {b2, std::nullopt, 0.0}});
}

GibbsComposition compose_gibbs(const std::vector<CompositionFactor>& factors_in_order) {
  GibbsComposition out;
  double w = 1.0;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  double input_error = 0.0;  // Σ of the factors' relative errors: normwise on the quaternions
  for (std::size_t k = 0; k < factors_in_order.size(); ++k) {
    const CompositionFactor& f = factors_in_order[k];
    if (!f.gibbs && !f.half_turn_axis) return {std::nullopt, kNotRotation, out.half_turn_steps, 1.0, 0.0, std::nullopt};
    // (1, bₖ) ∝ qₖ, or (0, ω) for a half turn, scaled by a power of two (exact) so that a
    // |bₖ| of 1e308 cannot overflow the products.
    int factor_exponent = 0;
    const Eigen::Vector3d& raw = f.gibbs ? *f.gibbs : *f.half_turn_axis;
    std::frexp(std::max(f.gibbs ? 1.0 : 0.0, raw.cwiseAbs().maxCoeff()), &factor_exponent);
    const double wk = std::ldexp(f.gibbs ? 1.0 : 0.0, -factor_exponent);
    const Eigen::Vector3d vk = raw.unaryExpr([factor_exponent](double x) { return std::ldexp(x, -factor_exponent); });
    const Step s = multiply(wk, vk, w, v);
    out.condition_number = s.w == 0.0 ? std::numeric_limits<double>::infinity() : s.w_magnitude / std::abs(s.w);
    if (k > 0 && s.w == 0.0 && k + 1 < factors_in_order.size()) out.half_turn_steps.push_back(k + 1);
    input_error += f.relative_error;
    // Keep (w, v) of size about 1 by a power of two (exact): the quaternions are unnormalised.
    int exponent = 0;
    std::frexp(std::max(std::abs(s.w), s.v.cwiseAbs().maxCoeff()), &exponent);
    w = std::ldexp(s.w, -exponent);
    v = s.v.unaryExpr([exponent](double x) { return std::ldexp(x, -exponent); });
  }
  // A product of quaternions is normwise well conditioned (|q₂q₁| = |q₂||q₁|): the factors'
  // errors, and the rounding of the intermediate products (the last is compensated: relative),
  // reach b = v/w through |q|/|w| + |q|/|v|.
  const double n = static_cast<double>(factors_in_order.size());
  const double normwise = input_error + 4.0 * tol::rounding * std::max(0.0, n - 2.0);
  const double q_norm = std::sqrt(w * w + v.squaredNorm());
  const double v_norm = v.norm();
  out.relative_accuracy = 4.0 * tol::rounding;
  if (w != 0.0) out.relative_accuracy += normwise * (q_norm / std::abs(w) + (v_norm > 0.0 ? q_norm / v_norm : 0.0));
  Eigen::Vector4d q(w, v.x(), v.y(), v.z());
  if (q(0) < 0.0) q = -q;
  q /= q.norm();
  out.quaternion = Quaternion{q(0), q(1), q(2), q(3)};
  if (w == 0.0) {
    out.undefined_reason = factors_in_order.size() == 2 ? kHalfTurnOfTwo : kHalfTurn;
    return out;
  }
  out.gibbs = Eigen::Vector3d(v / w);
  return out;
}

GibbsComposition compose_gibbs(const std::vector<std::optional<Eigen::Vector3d>>& factors_in_order) {
  std::vector<CompositionFactor> factors;
  for (const auto& b : factors_in_order) factors.push_back({b, std::nullopt, 0.0});
  return compose_gibbs(factors);
}

Eigen::Matrix3d compose_matrices(const std::vector<Eigen::Matrix3d>& factors_in_order) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Identity();
  for (const Eigen::Matrix3d& f : factors_in_order) a = f * a;
  return a;
}

}  // namespace rotviz::core
