// SPDX-License-Identifier: MIT
#include "rotviz/core/eigen_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rotviz/core/so3.hpp"
#include "rotviz/core/tolerance.hpp"

namespace rotviz::core {

CharacteristicPolynomial characteristic_polynomial(const Eigen::Matrix3d& a) {
  const double cof_sum = (a(1, 1) * a(2, 2) - a(1, 2) * a(2, 1)) +
                         (a(0, 0) * a(2, 2) - a(0, 2) * a(2, 0)) +
                         (a(0, 0) * a(1, 1) - a(0, 1) * a(1, 0));
  return {-1.0, a.trace(), -cof_sum, determinant(a)};
}

Eigen::Matrix3d cofactor_matrix(const Eigen::Matrix3d& a) {
  Eigen::Matrix3d c;
  // The columns of a cofactor matrix are cross products of the other two columns (§3).
  c.col(0) = a.col(1).cross(a.col(2));
  c.col(1) = a.col(2).cross(a.col(0));
  c.col(2) = a.col(0).cross(a.col(1));
  return c;
}

std::array<std::complex<double>, 3> rotation_eigenvalues(double angle_rad) {
  const std::complex<double> e = std::polar(1.0, angle_rad);
  return {std::complex<double>(1.0, 0.0), e, std::conj(e)};
}

std::array<std::complex<double>, 3> eigenvalues_of_any(const Eigen::Matrix3d& a) {
  const double scale = a.cwiseAbs().maxCoeff();
  if (scale == 0.0) return {};
  const Eigen::EigenSolver<Eigen::Matrix3d> solver(a / scale, /*computeEigenvectors=*/false);
  std::array<std::complex<double>, 3> l{};
  for (int i = 0; i < 3; ++i) l[static_cast<std::size_t>(i)] = solver.eigenvalues()(i) * scale;
  // A real matrix has a real root and either two more or a conjugate pair; a pair's imaginary
  // parts are exact negatives of each other, a real root's imaginary part is exactly 0.
  std::sort(l.begin(), l.end(), [](const std::complex<double>& x, const std::complex<double>& y) {
    const bool xr = x.imag() == 0.0, yr = y.imag() == 0.0;
    if (xr != yr) return xr;
    if (xr) return x.real() > y.real();
    return x.imag() > y.imag();
  });
  return l;
}

std::optional<Eigen::Vector3d> rotation_axis_e1(const Eigen::Matrix3d& rotation) {
  return axis_angle_from_rotation(rotation).axis;
}

InPlaneBasis in_plane_basis(const AxisAngle& axis_angle) {
  if (!axis_angle.axis) return {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
  const Eigen::Vector3d& w = *axis_angle.axis;
  Eigen::Index k = 0;
  w.cwiseAbs().minCoeff(&k);
  Eigen::Vector3d c2 = Eigen::Vector3d::Unit(k) - w(k) * w;
  c2.normalize();
  return {c2, w.cross(c2)};
}

ComplexPair c2_c3_from_eigenvectors_eq13_14(const Eigen::Vector3cd& e2, const Eigen::Vector3cd& e3) {
  const std::complex<double> j(0.0, 1.0);
  return {0.5 * (e2 + e3), (0.5 * j) * (e2 - e3)};
}

InPlaneBasis in_plane_basis_from_eigenvector(const Eigen::Vector3cd& e2) {
  const ComplexPair c = c2_c3_from_eigenvectors_eq13_14(e2, e2.conjugate());
  const double scale = std::numbers::sqrt2 / e2.norm();
  return {scale * c.c2.real(), scale * c.c3.real()};
}

std::optional<InPlaneBasis> in_plane_basis_by_eigen_solver(const Eigen::Matrix3d& rotation) {
  const Eigen::ComplexEigenSolver<Eigen::Matrix3d> solver(rotation);
  if (solver.info() != Eigen::Success) return std::nullopt;
  Eigen::Index k = 0;
  const double sin_phi = solver.eigenvalues().imag().maxCoeff(&k);
  if (sin_phi <= tol::zero_angle_rad) return std::nullopt;
  return in_plane_basis_from_eigenvector(solver.eigenvectors().col(k));
}

}  // namespace rotviz::core
