// SPDX-License-Identifier: MIT
#include "rotviz/core/analysis.hpp"

#include <atomic>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/eigen_analysis.hpp"
#include "rotviz/core/exact_trig.hpp"
#include "rotviz/core/scaled_norm.hpp"

namespace rotviz::core {

void CheckList::add(const char* name, double residual) {
  assert(size_ < capacity && "CheckList::capacity is too small for analyze()");
  if (size_ < capacity) items_[size_++] = Check{name, residual};
}

const Check* CheckList::find(std::string_view name) const {
  for (const Check& c : *this) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

double CheckList::max_residual() const {
  double m = 0.0;
  for (const Check& c : *this) m = std::max(m, c.residual);
  return m;
}

namespace {

constexpr const char* kReflection = "not a rotation: det = -1 (improper: a plane reflection, a rotoreflection or -I)";
constexpr const char* kNotOrthogonal =
    "not a rotation: A is not orthogonal within the tolerance (‖AᵀA − I‖_F or |det A| − 1 too large)";
constexpr const char* kReflectionCayley =
    "det = -1: -1 is an eigenvalue of every improper orthogonal matrix, so A + I is singular and "
    "eq. (1) does not exist (eq. (4) gives only det +1)";
constexpr const char* kHalfTurnCayley =
    "φ = π: eigenvalue -1 is repeated, so A + I is singular (tan(φ/2) is infinite)";
constexpr const char* kNotRotationPlane =
    "A is not orthogonal: there is no rotation axis, so no plane D to project onto";
constexpr const char* kImproperPlane =
    "det A = -1: the plane D ⟂ the axis is invariant (A turns it by φ', or fixes it) and the "
    "projections onto it are shown, but A also reflects the axis: the rhombus relation of §4 is a rotation's";
constexpr const char* kInversionPlane =
    "A = -I: every plane through the origin is invariant, so there is no one plane D; v₁ = -v₀";

/// Eq. (10): −(λ − 1)(λ² − 2cosφ λ + 1).
std::complex<double> factored_char_poly(std::complex<double> lambda, double cos_phi) {
  return -(lambda - 1.0) * (lambda * lambda - 2.0 * cos_phi * lambda + 1.0);
}

void analyze_rhombus(RotationAnalysis& out, const Eigen::Matrix3d& a, const AxisAngle& aa,
                     const Eigen::Vector3d& v0) {
  const Rhombus& r = out.rhombus.emplace(rhombus_for_point(a, aa, v0));
  out.checks.add("v1_norm", std::abs(scaled_norm(r.v1) - scaled_norm(r.v0)));
  if (out.gibbs) out.checks.add("d_minus_eq_B_d_plus", (r.d_minus - out.gibbs->cross(r.d_plus)).norm());
  out.checks.add("d_plus_perp_d_minus", std::abs(r.d_plus.dot(r.d_minus)));
  if (aa.axis) {
    out.checks.add("projections_in_D",
                   std::abs(aa.axis->dot(*r.v0_star)) + std::abs(aa.axis->dot(*r.v1_star)));
  }
  if (r.angle_rad) out.checks.add("tan_half_angle", std::abs(*r.angle_rad - aa.angle_rad));
}

/// What exists for every finite A: eigenvalues, v₁ = A v₀, d⁺, d⁻.
void analyze_any_matrix(RotationAnalysis& out, const Eigen::Matrix3d& a,
                        const std::optional<Eigen::Vector3d>& point) {
  const char* plane_reason = kNotRotationPlane;
  const Eigen::Vector3d* normal = nullptr;
  if (out.improper) {
    plane_reason = out.improper->axis ? kImproperPlane : kInversionPlane;
    if (out.improper->axis) normal = &*out.improper->axis;
  }
  // det −1: −1 (the axis) first, then e^{±jφ'}, for every kind (a plane reflection is −1, 1, 1).
  std::array<std::complex<double>, 3> lambda;
  if (out.improper) {
    const SinCos t = sin_cos(out.improper->angle_rad);
    lambda = {std::complex<double>(-1.0, 0.0), std::complex<double>(t.cos, t.sin), std::complex<double>(t.cos, -t.sin)};
  } else {
    lambda = eigenvalues_of_any(a);
  }
  out.eigenvalues = lambda;
  const CharacteristicPolynomial p = characteristic_polynomial(a);
  double char_residual2 = 0.0;
  for (const std::complex<double>& l : lambda) char_residual2 = std::max(char_residual2, std::norm(p(l)));
  out.checks.add("char_poly_at_eigenvalues", std::sqrt(char_residual2));
  if (point) {
    Rhombus& r = out.rhombus.emplace();
    r.v0 = *point;
    r.v1 = a * *point;
    r.d_plus = r.v1 + r.v0;
    r.d_minus = r.v1 - r.v0;
    if (normal) {  // the invariant plane D ⟂ n (or ω') of an improper A, and the projections onto it
      r.v0_star = r.v0 - normal->dot(r.v0) * *normal;
      r.v1_star = r.v1 - normal->dot(r.v1) * *normal;
    }
    r.angle_undefined_reason = plane_reason;
  }
}

std::atomic<std::uint64_t> g_analyze_count{0};

}  // namespace

std::uint64_t analyze_count() { return g_analyze_count.load(std::memory_order_relaxed); }

RotationAnalysis analyze(const Eigen::Matrix3d& a, const std::optional<Eigen::Vector3d>& point,
                         const OrthogonalityTolerance& tolerance, const std::optional<Quaternion>& given_half_angle) {
  g_analyze_count.fetch_add(1, std::memory_order_relaxed);
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  RotationAnalysis out;
  out.matrix = a;
  out.determinant = determinant(a);
  out.orthogonality_residual = orthogonality_residual(a);
  out.classification = classify(out.orthogonality_residual, out.determinant, tolerance);
  out.checks.add("orthogonality", out.orthogonality_residual);
  out.checks.add("det", std::abs(std::abs(out.determinant) - 1.0));
  if (!a.allFinite()) {  // core's contract is a finite A; say so rather than compute NaNs
    out.not_rotation_reason = kNotOrthogonal;
    out.gibbs_undefined_reason = kNotOrthogonal;
    return out;
  }
  if (out.classification == Classification::reflection) {
    out.not_rotation_reason = kReflection;
    out.gibbs_undefined_reason = kReflectionCayley;
    const ImproperOrthogonal& im = out.improper.emplace(improper_orthogonal(a, out.orthogonality_residual));
    const AxisAngle minus = axis_angle_from_rotation(-a, out.orthogonality_residual);
    out.skew_uncertainty = minus.skew_uncertainty;
    out.angle_uncertainty_rad = 0.5 * minus.skew_uncertainty;
    out.axis_uncertainty_rad = minus.axis_uncertainty_rad;
    const Eigen::Vector3d w = im.axis.value_or(Eigen::Vector3d::UnitZ());  // inversion: any axis
    out.checks.add("improper_form", (rotoreflection(w, im.angle_rad) - a).norm());
    analyze_any_matrix(out, a, point);
    return out;
  }
  if (out.classification == Classification::not_orthogonal) {
    out.not_rotation_reason = kNotOrthogonal;
    out.gibbs_undefined_reason = kNotOrthogonal;
    analyze_any_matrix(out, a, point);
    return out;
  }

  // φ, ω (axis_angle.hpp), at the data's accuracy: the entries' error is at least what the
  // orthogonality residual shows.
  AxisAngle aa = axis_angle_from_rotation(a, out.orthogonality_residual);
  out.skew_uncertainty = aa.skew_uncertainty;
  if (given_half_angle) {
    // The input's own half-angle (spec.hpp quaternion_from_spec): φ, ω, b and q to rounding,
    // where A's entries know b only to ε/(π − φ) relative. A's uncertainties stay in skew_uncertainty.
    aa = axis_angle_from_unit_quaternion(*given_half_angle);
    out.half_angle_source = "input";
    out.angle_uncertainty_rad = 4.0 * tol::rounding * aa.angle_rad;
    out.axis_uncertainty_rad = aa.axis ? 4.0 * tol::rounding : 0.0;
  } else {
    out.half_angle_source = "matrix";
    out.angle_uncertainty_rad = 0.5 * aa.skew_uncertainty;
    out.axis_uncertainty_rad = aa.axis_uncertainty_rad;
  }
  const double phi = aa.angle_rad;
  // sin(φ/2), cos(φ/2) straight from A give every trigonometric value below (tan(φ/2), e^{±jφ}, q).
  const double s_half = aa.sin_half;
  const double c_half = aa.cos_half;
  const double sin_phi = 2.0 * s_half * c_half;
  const double one_minus_cos = 2.0 * s_half * s_half;
  const double cos_phi = 1.0 - one_minus_cos;
  out.angle_rad = phi;
  out.axis = aa.axis;
  out.axis_sign_ambiguous = aa.axis_sign_ambiguous;
  Eigen::Matrix3d rodrigues = identity;
  if (aa.axis) {
    const Eigen::Vector3d& w = *aa.axis;
    const Eigen::Matrix3d wh = hat(w);
    rodrigues = identity + sin_phi * wh + one_minus_cos * (wh * wh);  // = rotation_from_axis_angle
    out.checks.add("axis_fixed", (a * w - w).norm());
    out.checks.add("rodrigues", (rodrigues - a).norm());
  }

  // b and B (eq. (1), §4). Without an axis φ = 0 within the data's accuracy, and b = 0.
  if (aa.axis_sign_ambiguous) {
    out.gibbs_undefined_reason = kHalfTurnCayley;
  } else {
    const Eigen::Vector3d b = aa.axis ? Eigen::Vector3d((s_half / c_half) * *aa.axis) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d bh = hat(b);
    out.gibbs = b;
    // b = (s/c) ω: from the input a few roundings; from A, c (φ > π/2) or s (φ ≤ π/2) carries
    // half of A's skew uncertainty against sin φ = 2sc, i.e. ε/(π − φ) near π.
    out.gibbs_relative_accuracy =
        given_half_angle || !aa.axis ? 4.0 * tol::rounding
                                     : 2.0 * tol::rounding + 0.5 * aa.skew_uncertainty / (2.0 * s_half * c_half);
    out.cayley_matrix = bh;
    // Eq. (1) as printed, on A itself: Bᵀ = (A + I)⁻ᵀ(A − I)ᵀ by a backward-stable LU solve.
    const Eigen::Matrix3d eq1 =
        (a + identity).transpose().partialPivLu().solve((a - identity).transpose()).transpose();
    out.cayley_matrix_eq1 = eq1;
    // Relative: both carry cond(A + I)·ε ≈ 2ε/(π − φ) relative error near π, where |b| is huge.
    out.checks.add("cayley_eq1_vs_gibbs", (eq1 - bh).norm() / std::max(1.0, bh.norm()));
    out.checks.add("cayley_eq1", (bh * (a + identity) - (a - identity)).norm());
    const Eigen::Matrix3d inv = (identity - bh).inverse();
    out.checks.add("cayley_eq4", (inv * (identity + bh) - a).norm());
    out.checks.add("cayley_other_order", ((identity + bh) * inv - a).norm());
    if (aa.axis) {
      out.checks.add("rodrigues_vs_cayley", (rodrigues - rotation_from_gibbs(b)).norm());
    }
  }

  // Eigenvalues by eqs. (11)–(12), checked against eq. (7) and its factored form eq. (10).
  const std::array<std::complex<double>, 3> lambda = {  // = rotation_eigenvalues(φ)
      std::complex<double>(1.0, 0.0), std::complex<double>(cos_phi, sin_phi),
      std::complex<double>(cos_phi, -sin_phi)};
  out.eigenvalues = lambda;
  const CharacteristicPolynomial p = characteristic_polynomial(a);
  // std::norm (|z|², no hypot) inside the loops, one sqrt at the end.
  double char_residual2 = 0.0;
  for (const std::complex<double>& l : lambda) char_residual2 = std::max(char_residual2, std::norm(p(l)));
  out.checks.add("char_poly_at_eigenvalues", std::sqrt(char_residual2));
  double factored_residual2 = 0.0;
  for (const std::complex<double> l : {std::complex<double>(0.0), std::complex<double>(1.0),
                                       std::complex<double>(-1.0), std::complex<double>(2.0),
                                       std::complex<double>(0.0, 1.0)}) {
    factored_residual2 = std::max(factored_residual2, std::norm(p(l) - factored_char_poly(l, cos_phi)));
  }
  out.checks.add("char_poly_factored", std::sqrt(factored_residual2));
  out.checks.add("cofactor", (cofactor_matrix(a) - a).norm());

  // c₂, c₃ and eqs. (15)–(16).
  const InPlaneBasis basis = in_plane_basis(aa);
  out.c2 = basis.c2;
  out.c3 = basis.c3;
  const Eigen::Vector3d normal = aa.axis ? *aa.axis : Eigen::Vector3d(basis.c2.cross(basis.c3));
  Eigen::Matrix3d frame;
  frame << basis.c2, basis.c3, normal;
  out.checks.add("c_basis", (frame.transpose() * frame - identity).norm());
  if (aa.axis) out.checks.add("c2_cross_c3_eq_axis", (basis.c2.cross(basis.c3) - *aa.axis).norm());
  out.checks.add("eq15", (a * basis.c2 - (basis.c2 * cos_phi + basis.c3 * sin_phi)).norm());
  out.checks.add("eq16", (a * basis.c3 - (-basis.c2 * sin_phi + basis.c3 * cos_phi)).norm());

  const Quaternion q = aa.axis ? Quaternion{c_half, s_half * aa.axis->x(), s_half * aa.axis->y(),
                                             s_half * aa.axis->z()}  // = quaternion_from_rotation
                               : Quaternion{};
  out.quaternion = q;
  out.checks.add("quaternion", (rotation_from_nonzero_quaternion(q) - a).norm());

  if (point) analyze_rhombus(out, a, aa, *point);
  return out;
}

}  // namespace rotviz::core
