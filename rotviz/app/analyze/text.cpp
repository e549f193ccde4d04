// SPDX-License-Identifier: MIT
#include "rotviz/app/analyze/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

#include "rotviz/core/tolerance.hpp"

namespace rotviz::app {
namespace {

std::string fmt(const char* format, double x) {
  if (!std::isfinite(x)) return "null";  // an overflow: the JSON's null, in the same word
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x + 0.0);  // + 0.0 turns -0 into 0
  // A value that rounds to zero prints as 0, never as "-0.000000" (or "-0.000000e+00").
  const bool negative_zero = buffer[0] == '-' && std::strpbrk(buffer + 1, "123456789") == nullptr;
  return negative_zero ? std::string(buffer + 1) : std::string(buffer);
}

/// One format for a group of numbers printed together (a matrix, a vector): fixed with 6
/// decimals when every entry shows in it, scientific when an entry reaches 1e5 or would print
/// as 0.000000 while being above the group's rounding (4ε of its largest entry).
bool needs_scientific(const double* x, int n) {
  double largest = 0.0;
  for (int i = 0; i < n; ++i) largest = std::max(largest, std::abs(x[i]));
  if (largest >= 1e5) return true;
  for (int i = 0; i < n; ++i) {
    const double m = std::abs(x[i]);
    if (m > 0.0 && m < 5e-7 && m > 4.0 * core::tol::rounding * largest) return true;
  }
  return false;
}

std::vector<std::string> format_group(const double* x, int n) {
  const char* f = needs_scientific(x, n) ? "%.6e" : "%.6f";
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) out.push_back(fmt(f, x[i]));
  return out;
}

/// A number alone: fixed with `decimals` where that shows it (1e-3 ≤ |x| < 1e5, or 0), else
/// scientific with as many significant digits, so 1e-200 rad is not printed as 0.
std::string scalar(double x, int decimals) {
  const double m = std::abs(x);
  char format[16];
  std::snprintf(format, sizeof format, (m == 0.0 || (m >= 1e-3 && m < 1e5)) ? "%%.%df" : "%%.%de", decimals);
  return fmt(format, x);
}

std::string vec(const Eigen::Vector3d& v) {
  const auto s = format_group(v.data(), 3);
  return "(" + s[0] + ", " + s[1] + ", " + s[2] + ")";
}

/// Display width of UTF-8 text in a terminal: one column per code point (no wide glyphs here).
std::size_t columns(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

/// A matrix as three aligned rows with bracket glyphs, the name on the middle row. Every column
/// is as wide as its widest entry (right-aligned, one space apart), whatever the magnitude.
std::string matrix(const std::string& name, const Eigen::Matrix3d& m) {
  static const char* const kLeft[] = {"⎡", "⎢", "⎣"};
  static const char* const kRight[] = {"⎤", "⎥", "⎦"};
  double entries[9];
  for (int i = 0; i < 9; ++i) entries[i] = m(i / 3, i % 3);
  const auto text = format_group(entries, 9);
  std::size_t width[3] = {0, 0, 0};
  for (int i = 0; i < 9; ++i) width[i % 3] = std::max(width[i % 3], text[static_cast<std::size_t>(i)].size());
  const std::string pad(columns(name), ' ');
  std::string out;
  for (int r = 0; r < 3; ++r) {
    out += "  " + (r == 1 ? name : pad) + " " + kLeft[r];
    for (int c = 0; c < 3; ++c) {
      const std::string& t = text[static_cast<std::size_t>(3 * r + c)];
      out += ' ';
      out.append(width[c] - std::min(width[c], t.size()), ' ');  // right-aligned
      out += t;
    }
    out += std::string(" ") + kRight[r] + "\n";
  }
  return out;
}

std::string complex_text(const std::complex<double>& z) {
  const double parts[2] = {z.real(), std::abs(z.imag())};
  const auto s = format_group(parts, 2);
  return s[0] + (z.imag() < 0 ? " − " : " + ") + s[1] + "j";
}

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string eigenvalue_line(const std::array<std::complex<double>, 3>& l, bool rotation, bool improper = false) {
  if (rotation) {
    return "  λ₁ = " + complex_text(l[0]) + "    λ₂ = e^{+jφ} = " + complex_text(l[1]) +
           "    λ₃ = e^{−jφ} = " + complex_text(l[2]) + "\n";
  }
  if (improper) {  // det −1: always −1 (the axis), then e^{±jφ'} (analysis.hpp)
    return "  λ₁ = " + complex_text(l[0]) + "    λ₂ = e^{+jφ'} = " + complex_text(l[1]) +
           "    λ₃ = e^{−jφ'} = " + complex_text(l[2]) + "\n";
  }
  return "  λ₁ = " + complex_text(l[0]) + "    λ₂ = " + complex_text(l[1]) + "    λ₃ = " + complex_text(l[2]) + "\n";
}

std::string improper_text(const core::ImproperOrthogonal& im) {
  switch (im.kind) {
    case core::ImproperKind::plane_reflection:
      return "  a reflection in the plane with normal n = " + vec(*im.axis) + ": A = I − 2nnᵀ\n";
    case core::ImproperKind::point_inversion:
      return "  the point inversion A = −I\n";
    case core::ImproperKind::rotoreflection:
      return "  a rotoreflection A = R(ω, φ)(I − 2ωωᵀ): a turn by φ = " + fmt("%.6f", degrees(im.angle_rad)) +
             "° about ω = " + vec(*im.axis) + " and the reflection in the plane ⟂ ω\n";
  }
  return {};
}

std::string point_text(const core::RotationAnalysis& a) {
  const auto& r = *a.rhombus;
  std::string out = "\n§2, §4 The rhombus of the point P₀\n";
  out += "  v₀ = " + vec(r.v0) + "    v₁ = A v₀ = " + vec(r.v1) + "\n";
  out += "  d⁺ = v₁ + v₀ = " + vec(r.d_plus) + "    d⁻ = v₁ − v₀ = " + vec(r.d_minus) + "\n";
  if (r.v0_star) out += "  v₀* = " + vec(*r.v0_star) + "    v₁* = " + vec(*r.v1_star) + "   (projections onto D)\n";
  if (r.angle_rad) {
    if (a.axis_sign_ambiguous.value_or(false)) {
      // v₁* = −v₀*: the ratio's denominator is 0, so the relation itself says nothing at π.
      out += "  φ from tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*|: undefined at φ = π (|v₁* + v₀*| = 0); "
             "2·atan2(|v₁* − v₀*|, |v₁* + v₀*|) = " + fmt("%.6f°", degrees(*r.angle_rad)) + "\n";
    } else {
      out += "  φ from tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*|: " + fmt("%.6f°", degrees(*r.angle_rad)) + "\n";
    }
  } else {
    out += "  φ from the projections: " + std::string(r.angle_undefined_reason) + "\n";
  }
  return out;
}

std::string checks_text(const core::RotationAnalysis& a) {
  std::string out = "\nChecks (residual of each identity)\n";
  for (const auto& check : a.checks) {
    char line[96];
    std::snprintf(line, sizeof line, "  %-28s %.2e\n", check.name, check.residual);
    out += line;
  }
  return out;
}

}  // namespace

std::string number_text(double x, int decimals) { return scalar(x, decimals); }
std::string vector_text(const Eigen::Vector3d& v) { return vec(v); }
std::string matrix_text(const std::string& name, const Eigen::Matrix3d& m) { return matrix(name, m); }

std::string analysis_to_text(const core::RotationAnalysis& a) {
  std::string out = "§1 The matrix\n" + matrix("A =", a.matrix);
  out += "  det A = " + scalar(a.determinant, 9) + "    ‖AᵀA − I‖_F = " + fmt("%.3e", a.orthogonality_residual) +
         "    → " + core::to_string(a.classification) + "\n";
  if (a.not_rotation_reason) {
    out += "  " + std::string(a.not_rotation_reason) + "; the rotation-only results do not exist.\n";
    if (a.improper) {
      out += improper_text(*a.improper);
      out += "  Cayley's formula does not apply: " + std::string(a.gibbs_undefined_reason) + ".\n";
    }
    if (a.eigenvalues) out += "\n§3 Eigenvalues\n" + eigenvalue_line(*a.eigenvalues, false, a.improper.has_value());
    if (a.rhombus) out += point_text(a);
    return out + checks_text(a);
  }

  out += "\n§3.1 Euler's theorem: a rotation by φ about ω\n";
  out += "  φ = " + scalar(degrees(*a.angle_rad), 6) + "° = " + scalar(*a.angle_rad, 9) + " rad" +
         "   (data's accuracy at the ends 0 and π: ±" + fmt("%.1e", *a.angle_uncertainty_rad) + " rad)\n";
  if (a.axis) {
    out += "  ω = " + vec(*a.axis) +
           (*a.axis_sign_ambiguous ? "   (half turn: −ω is the same rotation; first non-zero component positive)" : "") +
           "\n";
  } else {
    out += "  ω: none (φ = 0 within the data's accuracy, every direction is fixed)\n";
  }

  out += "\n§2 Cayley's formula and §4 the Gibbs vector\n";
  if (a.cayley_matrix_eq1) {
    out += matrix("B = (A − I)(A + I)⁻¹ =", *a.cayley_matrix_eq1);
    const bool from_input = a.half_angle_source && std::string_view(a.half_angle_source) == "input";
    out += "  b = tan(φ/2) ω = " + vec(*a.gibbs) + "   (to ±" + fmt("%.1e", *a.gibbs_relative_accuracy) +
           (from_input ? " relative, from the input's half-angle" : " relative, from A's entries") + "; B = b̂ to " +
           fmt("%.1e", a.checks.find("cayley_eq1_vs_gibbs")->residual) + " relative)\n";
  } else {
    out += "  B and b do not exist: " + std::string(a.gibbs_undefined_reason) + "\n";
  }

  out += "\n§3 Eigenvalues and the invariant plane\n";
  out += eigenvalue_line(*a.eigenvalues, true);
  out += "  c₂ = " + vec(*a.c2) + "    c₃ = " + vec(*a.c3) +
         (a.axis ? "    (c₂ × c₃ = ω)\n" : "    (φ = 0: every plane is invariant and there is no ω; this pair is a convention)\n");
  const auto& q = *a.quaternion;
  const Eigen::Vector4d qv(q.w, q.x, q.y, q.z);
  const auto qs = format_group(qv.data(), 4);
  out += "  quaternion (w, x, y, z) = (" + qs[0] + ", " + qs[1] + ", " + qs[2] + ", " + qs[3] + ")\n";

  if (a.rhombus) out += point_text(a);
  return out + checks_text(a);
}

}  // namespace rotviz::app
