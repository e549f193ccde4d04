// SPDX-License-Identifier: MIT
#include "rotviz/core/analysis.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <algorithm>
#include <cassert>
#include <cmath>

#include "rotviz/core/axis_angle.hpp"
#include "rotviz/core/cayley.hpp"
#include "rotviz/core/eigen_analysis.hpp"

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

constexpr const char* kReflection = "not a rotation: det = -1 (reflection)";
constexpr const char* kNotOrthogonal =
    "not a rotation: A is not orthogonal within the tolerance (‖AᵀA − I‖_F or |det A| − 1 too large)";
constexpr const char* kReflectionCayley =
    "det = -1: every orthogonal reflection has eigenvalue -1, so A + I is singular";
constexpr const char* kHalfTurnCayley =
    "φ = π: eigenvalue -1 is repeated, so A + I is singular (tan(φ/2) is infinite)";

/// Eq. (10): −(λ − 1)(λ² − 2cosφ λ + 1).
std::complex<double> factored_char_poly(std::complex<double> lambda, double cos_phi) {
  return -(lambda - 1.0) * (lambda * lambda - 2.0 * cos_phi * lambda + 1.0);
}

void analyze_rhombus(RotationAnalysis& out, const Eigen::Matrix3d& a, const AxisAngle& aa,
                     const Eigen::Vector3d& v0) {
  const Rhombus& r = out.rhombus.emplace(rhombus_for_point(a, aa, v0));
  out.checks.add("v1_norm", std::abs(r.v1.norm() - r.v0.norm()));
  if (out.gibbs) out.checks.add("d_minus_eq_B_d_plus", (r.d_minus - out.gibbs->cross(r.d_plus)).norm());
  out.checks.add("d_plus_perp_d_minus", std::abs(r.d_plus.dot(r.d_minus)));
  if (aa.axis) {
    out.checks.add("projections_in_D",
                   std::abs(aa.axis->dot(*r.v0_star)) + std::abs(aa.axis->dot(*r.v1_star)));
  }
  if (r.angle_rad) out.checks.add("tan_half_angle", std::abs(*r.angle_rad - aa.angle_rad));
}

}  // namespace

RotationAnalysis analyze(const Eigen::Matrix3d& a, const std::optional<Eigen::Vector3d>& point,
                         const OrthogonalityTolerance& tolerance) {
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  RotationAnalysis out;
  out.matrix = a;
  out.determinant = determinant(a);
  out.orthogonality_residual = orthogonality_residual(a);
  out.classification = classify(out.orthogonality_residual, out.determinant, tolerance);
  out.checks.add("orthogonality", out.orthogonality_residual);
  out.checks.add("det", std::abs(std::abs(out.determinant) - 1.0));
  if (out.classification == Classification::reflection) {
    out.not_rotation_reason = kReflection;
    out.gibbs_undefined_reason = kReflectionCayley;
    return out;
  }
  if (out.classification == Classification::not_orthogonal) {
    out.not_rotation_reason = kNotOrthogonal;
    out.gibbs_undefined_reason = kNotOrthogonal;
    return out;
  }

  // φ, ω (axis_angle.hpp).
  const AxisAngle aa = axis_angle_from_rotation(a);
  const double phi = aa.angle_rad;
  // One sincos of φ/2 gives every trigonometric value below (φ, tan(φ/2), e^{±jφ}, q).
  const double s_half = std::sin(0.5 * phi);
  const double c_half = std::cos(0.5 * phi);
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

  // b and B (eq. (1), §4). Without an axis b = vee(A − Aᵀ)/(1 + tr A), exact for a rotation
  // (tan(φ/2) = sinφ/(1 + cosφ)) and keeping the tiny rotation that has no reliable axis.
  if (aa.axis_sign_ambiguous) {
    out.gibbs_undefined_reason = kHalfTurnCayley;
  } else {
    const Eigen::Vector3d b = aa.axis ? Eigen::Vector3d((s_half / c_half) * *aa.axis)
                                      : Eigen::Vector3d(vee(a - a.transpose()) / (1.0 + a.trace()));
    const Eigen::Matrix3d bh = hat(b);
    out.gibbs = b;
    out.cayley_matrix = bh;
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
                               : quaternion_from_rotation(a, aa);
  out.quaternion = q;
  out.checks.add("quaternion", (rotation_from_nonzero_quaternion(q) - a).norm());

  if (point) analyze_rhombus(out, a, aa, *point);
  return out;
}

}  // namespace rotviz::core
