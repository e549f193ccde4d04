// SPDX-License-Identifier: MIT
#include "rotviz/app/analysis_text.hpp"

#include <algorithm>
#include <cstdio>
#include <numbers>
#include <string>

namespace rotviz::app {
namespace {

std::string fmt(const char* format, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

std::string num(double x) { return fmt("%10.6f", x + 0.0); }  // + 0.0 turns -0 into 0

std::string vec(const Eigen::Vector3d& v) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "(%.6f, %.6f, %.6f)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buffer;
}

/// Display width of UTF-8 text in a terminal: one column per code point (no wide glyphs here).
std::size_t columns(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// A matrix as three aligned rows with bracket glyphs, the name on the middle row.
std::string matrix(const std::string& name, const Eigen::Matrix3d& m) {
  static const char* const kLeft[] = {"⎡", "⎢", "⎣"};
  static const char* const kRight[] = {"⎤", "⎥", "⎦"};
  const std::string pad(columns(name), ' ');
  std::string out;
  for (int r = 0; r < 3; ++r) {
    out += "  " + (r == 1 ? name : pad) + " " + kLeft[r];
    for (int c = 0; c < 3; ++c) out += num(m(r, c));
    out += std::string(" ") + kRight[r] + "\n";
  }
  return out;
}

std::string complex_text(const std::complex<double>& z) {
  return fmt("%.6f", z.real() + 0.0) + (z.imag() < 0 ? " − " : " + ") + fmt("%.6f", std::abs(z.imag())) + "j";
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

std::string analysis_to_text(const core::RotationAnalysis& a) {
  std::string out = "§1 The matrix\n" + matrix("A =", a.matrix);
  out += "  det A = " + fmt("%.9f", a.determinant) + "    ‖AᵀA − I‖_F = " + fmt("%.3e", a.orthogonality_residual) +
         "    → " + core::to_string(a.classification) + "\n";
  if (a.not_rotation_reason) {
    out += "  " + std::string(a.not_rotation_reason) + "; the rotation-only results do not exist.\n";
    return out;
  }

  out += "\n§3.1 Euler's theorem: a rotation by φ about ω\n";
  out += "  φ = " + fmt("%.6f", degrees(*a.angle_rad)) + "° = " + fmt("%.9f", *a.angle_rad) + " rad\n";
  if (a.axis) {
    out += "  ω = " + vec(*a.axis) + (*a.axis_sign_ambiguous ? "   (half turn: −ω is the same rotation)" : "") + "\n";
  } else {
    out += "  ω: none (φ = 0, every direction is fixed)\n";
  }

  out += "\n§2 Cayley's formula and §4 the Gibbs vector\n";
  if (a.cayley_matrix) {
    out += matrix("B = (A − I)(A + I)⁻¹ =", *a.cayley_matrix);
    out += "  b = tan(φ/2) ω = " + vec(*a.gibbs) + "\n";
  } else {
    out += "  B and b do not exist: " + std::string(a.gibbs_undefined_reason) + "\n";
  }

  out += "\n§3 Eigenvalues and the invariant plane\n";
  const auto& l = *a.eigenvalues;
  out += "  λ₁ = " + complex_text(l[0]) + "    λ₂ = e^{+jφ} = " + complex_text(l[1]) +
         "    λ₃ = e^{−jφ} = " + complex_text(l[2]) + "\n";
  out += "  c₂ = " + vec(*a.c2) + "    c₃ = " + vec(*a.c3) + "    (c₂ × c₃ = ω)\n";
  const auto& q = *a.quaternion;
  char quaternion[128];
  std::snprintf(quaternion, sizeof quaternion, "  quaternion (w, x, y, z) = (%.6f, %.6f, %.6f, %.6f)\n", q.w + 0.0,
                q.x + 0.0, q.y + 0.0, q.z + 0.0);
  out += quaternion;

  if (a.rhombus) {
    const auto& r = *a.rhombus;
    out += "\n§2, §4 The rhombus of the point P₀\n";
    out += "  v₀ = " + vec(r.v0) + "    v₁ = A v₀ = " + vec(r.v1) + "\n";
    out += "  d⁺ = v₁ + v₀ = " + vec(r.d_plus) + "    d⁻ = v₁ − v₀ = " + vec(r.d_minus) + "\n";
    if (r.v0_star) out += "  v₀* = " + vec(*r.v0_star) + "    v₁* = " + vec(*r.v1_star) + "   (projections onto D)\n";
    if (r.angle_rad) {
      out += "  φ from tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*|: " + fmt("%.6f°", degrees(*r.angle_rad)) + "\n";
    } else {
      out += "  φ from the projections: " + std::string(r.angle_undefined_reason) + "\n";
    }
  }

  out += "\nChecks (residual of each identity)\n";
  for (const auto& check : a.checks) {
    char line[96];
    std::snprintf(line, sizeof line, "  %-28s %.2e\n", check.name, check.residual);
    out += line;
  }
  return out;
}

}  // namespace rotviz::app
