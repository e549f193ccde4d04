// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/panel.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "rotviz/core/analysis.hpp"

namespace rotviz::render::figure {

namespace {

// Every literal the panel prints (panel_words): fonts build their glyph ranges from these.
namespace txt {
constexpr const char* A = "A";
constexpr const char* B = "B";
constexpr const char* det = "det A";
constexpr const char* orth = "‖AᵀA − I‖";
constexpr const char* phi = "φ";
constexpr const char* omega = "ω";
constexpr const char* b = "b";
constexpr const char* eq = " = ";
constexpr const char* rad = " rad";
constexpr const char* b_def = "= tan(φ/2) ω";
constexpr const char* B_def = "= (A − I)(A + I)⁻¹";
constexpr const char* lambda1 = "λ₁";
constexpr const char* lambda23 = "λ₂, λ₃";
constexpr const char* e = "e";
constexpr const char* pm_j_phi = "±jφ";
constexpr const char* j = " j";
constexpr const char* eigen_axis = "  (axis ω)";
constexpr const char* residual = "‖d⁻ − B d⁺‖";
constexpr const char* no_point = "no point v₀ given";
constexpr const char* no_gibbs_pi = "do not exist at φ = π";
constexpr const char* no_gibbs = "do not exist";
constexpr const char* b_B = "b, B";
constexpr const char* no_axis = "undefined at φ = 0 (every axis is fixed)";
constexpr const char* half_turn = "  or −ω (half turn)";
constexpr const char* no_B = "B does not exist at φ = π";
constexpr const char* t = "t";
constexpr const char* phi_t = "φ(t)";
constexpr const char* A_t = "A(t)";
constexpr const char* frame = "frame";
constexpr const char* sep = "   ";
constexpr const char* not_rotation = "not a rotation";
constexpr const char* matrix_eq = " =";
// §2: the rhombus
constexpr const char* d_plus = "d⁺";
constexpr const char* d_minus = "d⁻";
constexpr const char* dot = "d⁺ · d⁻";
constexpr const char* perp = "d⁺ ⊥ d⁻";
constexpr const char* norms = "|v₀|, |v₁|";
constexpr const char* B_d_plus = "B d⁺";
constexpr const char* is_d_minus = "= d⁻";
// §3: the invariant plane
constexpr const char* c2 = "c₂";
constexpr const char* c3 = "c₃";
constexpr const char* c2_minus_jc3 = "c₂ − j c₃";
constexpr const char* c2_plus_jc3 = "c₂ + j c₃";
constexpr const char* of_lambda2 = "eigenvector of λ₂ = e";
constexpr const char* of_lambda3 = "eigenvector of λ₃ = e";
constexpr const char* j_phi = "jφ";
constexpr const char* minus_j_phi = "−jφ";
constexpr const char* c_cross = "|c₂ × c₃ − ω|";
constexpr const char* no_plane = "D is not determined at φ = 0";
// §3.1: Euler angles
constexpr const char* euler = "Euler";
constexpr const char* intrinsic = "intrinsic";
constexpr const char* extrinsic = "extrinsic";
constexpr const char* product = "A = R";
constexpr const char* R = " R";
constexpr const char* not_euler = "the rotation was not given as Euler angles";
// §4: tan(φ/2)
constexpr const char* tan_half = "tan(φ/2)";
constexpr const char* tan_ratio = "|v₁* − v₀*| / |v₁* + v₀*|";
constexpr const char* b_norm = "|b|";
constexpr const char* infinite_at_pi = "∞ at φ = π";
constexpr const char* over = " / ";
}  // namespace txt

// ---- numbers: typographic minus (U+2212, as wide as a digit in DejaVu Sans Mono), no "−0.000"

std::string with_minus(const char* s) {
  std::string out;
  for (const char* p = s; *p; ++p) {
    if (*p == '-') out += "−";
    else out += *p;
  }
  return out;
}

/// A small non-negative residual as "4.4 × 10" and the exponent "−17" (printed raised);
/// exactly 0 prints "0", values in [0.01, 1000) print fixed with no exponent.
struct Scientific {
  std::string mantissa, exponent;
};
Scientific scientific(double v) {
  if (v == 0.0) return {"0", ""};
  if (!std::isfinite(v)) return {"∞", ""};
  int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));
  double mantissa = v / std::pow(10.0, exponent);
  if (std::abs(mantissa) >= 9.95) mantissa /= 10.0, ++exponent;
  if (exponent >= -2 && exponent <= 2) return {format_fixed(v, 0, 4), ""};
  std::string m = format_fixed(mantissa, 0, 1);
  m += " × 10";
  return {m, with_minus(std::to_string(exponent).c_str())};
}

/// Concatenation by append (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string).
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string out;
  (out.append(parts), ...);
  return out;
}

std::string vector3(const Eigen::Vector3d& v) {
  return cat(std::string_view("("), format_fixed(v.x(), 6, 3), std::string_view(", "), format_fixed(v.y(), 6, 3),
             std::string_view(", "), format_fixed(v.z(), 6, 3), std::string_view(")"));
}
std::string matrix_row(const Eigen::Matrix3d& m, int r) {
  return cat(format_fixed(m(r, 0), 6, 3), std::string_view("  "), format_fixed(m(r, 1), 6, 3), std::string_view("  "),
             format_fixed(m(r, 2), 6, 3));
}

// ---- rows ----------------------------------------------------------------------------------

Span name(std::string s) { return {SpanStyle::name, std::move(s)}; }
Span word(std::string s) { return {SpanStyle::word, std::move(s)}; }
Span number(std::string s) { return {SpanStyle::number, std::move(s)}; }
Span note(std::string s, bool spaced = false) { return {SpanStyle::note, std::move(s), spaced}; }
Span superscript(std::string s) { return {SpanStyle::superscript, std::move(s)}; }

/// `label` at the left, `value` at the value column.
PanelRow field(std::string label, std::vector<Span> value) {
  PanelRow r;
  r.lead = {name(std::move(label))};
  r.value = std::move(value);
  return r;
}
/// A line of spans from the left edge.
PanelRow line(std::vector<Span> spans) {
  PanelRow r;
  r.lead = std::move(spans);
  return r;
}
PanelRow matrix(std::string label, const Eigen::Matrix3d& m, std::string note_text) {
  PanelRow r;
  r.kind = PanelRow::Kind::matrix;
  r.lead = {name(std::move(label))};
  for (int k = 0; k < 3; ++k) r.matrix[static_cast<std::size_t>(k)] = matrix_row(m, k);
  r.note = std::move(note_text);
  return r;
}
PanelRow kind(PanelRow::Kind k) {
  PanelRow r;
  r.kind = k;
  return r;
}
/// A row the compact form keeps.
PanelRow essential(PanelRow r) {
  r.essential = true;
  return r;
}

/// A residual: "0", a short fixed number, or "4.4 × 10" with the exponent raised.
std::vector<Span> residual(double v) {
  const Scientific sc = scientific(v);
  std::vector<Span> out{number(sc.mantissa)};
  if (!sc.exponent.empty()) out.push_back(superscript(sc.exponent));
  return out;
}

// ---- one function per section of the panel ---------------------------------------------------

/// A, det A and ‖AᵀA − I‖: for every matrix.
void matrix_section(PanelContent& p, const core::RotationAnalysis& a) {
  p.rows.push_back(essential(matrix(txt::A, a.matrix, "")));
  p.rows.push_back(kind(PanelRow::Kind::gap));
  p.rows.push_back(field(txt::det, {number(format_fixed(a.determinant, 0, 6))}));
  p.rows.push_back(field(txt::orth, residual(a.orthogonality_residual)));
}

/// φ, ω, λ₁, λ₂,₃ as one group, with the eigenvalue circle beside them.
void angle_axis_section(PanelContent& p, const core::RotationAnalysis& a) {
  const double phi = *a.angle_rad;
  PanelRow group = kind(PanelRow::Kind::group);
  group.essential = true;
  group.group.push_back(essential(field(txt::phi, {number(cat(format_fixed(phi * 180.0 / M_PI, 0, 4), std::string_view("°"))),
                                         word(txt::eq), number(format_fixed(phi, 0, 6)), note(txt::rad)})));
  if (a.axis) {
    std::vector<Span> omega{number(vector3(*a.axis))};
    if (a.axis_sign_ambiguous.value_or(false)) omega.push_back(note(txt::half_turn));
    group.group.push_back(essential(field(txt::omega, std::move(omega))));
  } else {
    group.group.push_back(essential(field(txt::omega, {note(txt::no_axis)})));
  }
  if (a.eigenvalues) {
    const auto& ev = *a.eigenvalues;
    std::vector<Span> l1{number(format_fixed(ev[0].real(), 0, 0))};
    if (a.axis) l1.push_back(note(txt::eigen_axis));  // at φ = 0 every vector is an eigenvector
    group.group.push_back(field(txt::lambda1, std::move(l1)));
    // e^{±jφ} = cos φ ± j sin φ, read from core's λ₂ = e^{+jφ}.
    group.group.push_back(field(
        txt::lambda23, {word(txt::e), superscript(txt::pm_j_phi), word(txt::eq),
                        number(cat(format_fixed(ev[1].real(), 0, 3), std::string_view(" ± "),
                                   format_fixed(std::abs(ev[1].imag()), 0, 3))),
                        number(txt::j)}));
    group.circle = EigenCircle{{ev[0], ev[1], ev[2]}, phi};
  }
  p.rows.push_back(std::move(group));
}

/// b and B, or why they do not exist.
void gibbs_section(PanelContent& p, const core::RotationAnalysis& a) {
  if (a.gibbs && a.cayley_matrix) {
    p.rows.push_back(essential(field(txt::b, {number(vector3(*a.gibbs)), note(txt::b_def, true)})));
    p.rows.push_back(matrix(txt::B, *a.cayley_matrix, txt::B_def));
    p.rows.push_back(kind(PanelRow::Kind::gap));
  } else {
    const bool half_turn = a.gibbs_undefined_reason != nullptr && *a.angle_rad > M_PI / 2;
    p.rows.push_back(essential(field(txt::b_B, {note(half_turn ? txt::no_gibbs_pi : txt::no_gibbs)})));
  }
}

/// ‖d⁻ − B d⁺‖, or why there is none.
void rhombus_section(PanelContent& p, const core::RotationAnalysis& a) {
  if (const core::Check* c = a.checks.find("d_minus_eq_B_d_plus")) p.rows.push_back(essential(field(txt::residual, residual(c->residual))));
  else p.rows.push_back(essential(field(txt::residual, {note(a.rhombus ? txt::no_B : txt::no_point)})));
}

/// §2: the rhombus's identities with its numbers — d⁺ · d⁻ = 0, |v₀| = |v₁|, B d⁺ = d⁻.
void rhombus_identities_section(PanelContent& p, const core::RotationAnalysis& a) {
  if (!a.rhombus) {
    p.rows.push_back(essential(field(txt::perp, {note(txt::no_point)})));
    return;
  }
  const core::Rhombus& r = *a.rhombus;
  p.rows.push_back(field(txt::d_plus, {number(vector3(r.d_plus))}));
  p.rows.push_back(field(txt::d_minus, {number(vector3(r.d_minus))}));
  p.rows.push_back(essential(field(txt::dot, residual(r.d_plus.dot(r.d_minus)))));
  p.rows.push_back(field(txt::norms, {number(format_fixed(r.v0.norm(), 0, 4)), word(txt::eq),
                                      number(format_fixed(r.v1.norm(), 0, 4))}));
  if (a.cayley_matrix) {
    p.rows.push_back(field(txt::B_d_plus, {number(vector3(*a.cayley_matrix * r.d_plus)), note(txt::is_d_minus, true)}));
  } else {
    p.rows.push_back(field(txt::B_d_plus, {note(txt::no_B)}));
  }
}

/// §3: the basis c₂, c₃ of D and the eigenvectors c₂ ∓ j c₃ of λ₂,₃ = e^{±jφ} (eqs. (13)–(16)).
void eigenvectors_section(PanelContent& p, const core::RotationAnalysis& a) {
  if (!a.axis || !a.c2 || !a.c3) {
    p.rows.push_back(essential(field(txt::c2, {note(txt::no_plane)})));
    return;
  }
  p.rows.push_back(essential(field(txt::c2, {number(vector3(*a.c2))})));
  p.rows.push_back(essential(field(txt::c3, {number(vector3(*a.c3))})));
  p.rows.push_back(line({word(txt::c2_minus_jc3), note(txt::of_lambda2, true), superscript(txt::j_phi)}));
  p.rows.push_back(line({word(txt::c2_plus_jc3), note(txt::of_lambda3, true), superscript(txt::minus_j_phi)}));
  if (const core::Check* c = a.checks.find("c2_cross_c3_eq_axis")) p.rows.push_back(field(txt::c_cross, residual(c->residual)));
}

/// An angle in degrees with as few decimals as it needs (at most 4): "60°", "12.5°".
std::string degrees(double deg) {
  std::string s = format_fixed(deg, 0, 4);
  if (s.find('.') != std::string::npos) {
    while (s.back() == '0') s.pop_back();
    if (s.back() == '.') s.pop_back();
  }
  return s + "°";
}

/// §3.1: the Euler angles the rotation was given in, and the product they stand for.
void euler_section(PanelContent& p, const std::optional<GivenEulerAngles>& e) {
  if (!e) {
    p.rows.push_back(essential(field(txt::euler, {note(txt::not_euler)})));
    return;
  }
  const auto& d = e->angles_deg;
  const bool intrinsic = !e->order.empty() && std::isupper(static_cast<unsigned char>(e->order[0]));
  p.rows.push_back(essential(field(txt::euler, {word(e->order), word(txt::eq),
                                      number(cat(std::string_view("("), degrees(d[0]), std::string_view(", "), degrees(d[1]),
                                                 std::string_view(", "), degrees(d[2]), std::string_view(")"))),
                                      note(intrinsic ? txt::intrinsic : txt::extrinsic, true)})));
  // Intrinsic ABC: A = R_A(α) R_B(β) R_C(γ); extrinsic abc: A = R_c(γ) R_b(β) R_a(α) (rotviz/core/euler.hpp).
  std::vector<Span> prod;
  for (int k = 0; k < 3; ++k) {
    const std::size_t i = static_cast<std::size_t>(intrinsic ? k : 2 - k);
    const char axis = i < e->order.size() ? static_cast<char>(std::tolower(static_cast<unsigned char>(e->order[i]))) : '?';
    prod.push_back(word(k == 0 ? txt::product : txt::R));
    prod.push_back(word(std::string(1, axis)));
    prod.push_back(number(cat(std::string_view("("), degrees(d[i]), std::string_view(")"))));
  }
  p.rows.push_back(line(std::move(prod)));
}

/// §4: tan(φ/2) = |v₁* − v₀*| / |v₁* + v₀*| = |b|, each side with its number.
void tan_half_section(PanelContent& p, const core::RotationAnalysis& a) {
  const double phi = *a.angle_rad;
  const bool half_turn = a.gibbs_undefined_reason != nullptr && phi > M_PI / 2;
  if (half_turn) p.rows.push_back(essential(field(txt::tan_half, {note(txt::infinite_at_pi)})));
  else p.rows.push_back(essential(field(txt::tan_half, {number(format_fixed(std::tan(phi / 2), 0, 6))})));
  if (a.rhombus && a.rhombus->v0_star && a.rhombus->v1_star && a.rhombus->angle_rad) {
    const Eigen::Vector3d& s0 = *a.rhombus->v0_star;
    const Eigen::Vector3d& s1 = *a.rhombus->v1_star;
    const double num = (s1 - s0).norm(), den = (s1 + s0).norm();
    std::vector<Span> ratio{word(txt::tan_ratio), word(txt::eq), number(format_fixed(num, 0, 4)), word(txt::over),
                            number(format_fixed(den, 0, 4))};
    if (den > 0) ratio.push_back(word(txt::eq)), ratio.push_back(number(format_fixed(num / den, 0, 6)));
    p.rows.push_back(line(std::move(ratio)));
  } else {
    p.rows.push_back(line({word(txt::tan_ratio), note(a.rhombus && a.rhombus->angle_undefined_reason
                                                          ? a.rhombus->angle_undefined_reason
                                                          : txt::no_point,
                                                      true)}));
  }
  if (a.gibbs) p.rows.push_back(field(txt::b_norm, {number(format_fixed(a.gibbs->norm(), 0, 6))}));
}

/// An animation frame: t and the frame number, φ(t) of each path, A(t), the timeline.
void animation_section(PanelContent& p, const PanelExtras& x) {
  p.rows.push_back(kind(PanelRow::Kind::separator));
  std::vector<Span> head;
  if (x.t) {
    head.push_back(name(txt::t));
    head.push_back(word(txt::eq));
    head.push_back(number(format_fixed(*x.t, 0, 3)));
  }
  if (x.frame_index && x.frame_count) {
    if (!head.empty()) head.push_back(word(txt::sep));
    head.push_back(name(txt::frame));
    head.push_back(number(cat(std::string_view(" "), std::to_string(*x.frame_index), std::string_view("/"),
                              std::to_string(std::max(0, *x.frame_count - 1)))));
  }
  if (!head.empty()) p.rows.push_back(essential(line(std::move(head))));
  auto angle_line = [&](double angle_rad, const std::string& path) {
    std::vector<Span> v{number(cat(format_fixed(angle_rad * 180.0 / M_PI, 8, 3), std::string_view("°")))};
    if (!path.empty()) v.push_back(note(cat(std::string_view("  "), path)));
    p.rows.push_back(essential(field(txt::phi_t, std::move(v))));
  };
  if (x.angle_t_rad) angle_line(*x.angle_t_rad, x.path_name);
  if (x.compare_angle_rad) angle_line(*x.compare_angle_rad, x.compare_name);
  if (x.pose) p.rows.push_back(matrix(txt::A_t, *x.pose, ""));
  if (x.progress) {
    PanelRow r = kind(PanelRow::Kind::timeline);
    r.timeline = Timeline{std::clamp(*x.progress, 0.0, 1.0), x.stage_starts, x.caption};
    p.rows.push_back(essential(std::move(r)));
  }
}

}  // namespace

std::string format_fixed(double v, int width, int decimals) {
  const double unit = std::pow(10.0, -decimals);
  if (std::abs(v) < 0.5 * unit) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%*.*f", width, decimals, v);
  return with_minus(buf);
}

PanelContent build_panel(const core::RotationAnalysis& a, const PanelExtras& x, const OverlayOptions& options) {
  PanelContent p;
  const auto& rows = options.rows;
  const auto has = [&](PanelSection s) { return std::find(rows.begin(), rows.end(), s) != rows.end(); };
  // The value column fits the names of the sections shown (the default set: as it always was).
  const auto names = [&](std::initializer_list<const char*> n) {
    for (const char* x : n) p.column_names.emplace_back(x);
  };
  if (has(PanelSection::matrix) || !a.angle_rad) names({txt::det, txt::orth});
  if (has(PanelSection::residual)) names({txt::residual});
  if (has(PanelSection::angle_axis)) names({txt::lambda23});
  if (has(PanelSection::gibbs)) names({txt::b_B});
  if (has(PanelSection::rhombus)) names({txt::dot, txt::norms, txt::B_d_plus});
  if (has(PanelSection::eigenvectors)) names({txt::c_cross});
  if (has(PanelSection::euler)) names({txt::euler});
  if (has(PanelSection::tan_half)) names({txt::tan_half, txt::b_norm});
  if (!a.angle_rad) {
    // Not a rotation: its matrix, det and ‖AᵀA − I‖ are all there is to say, whatever the rows.
    matrix_section(p, a);
    p.rows.push_back(line({note(txt::not_rotation)}));
    return p;
  }
  // A gap between sections; b, B brings its own (after B's brackets) and none before the residual.
  bool after_gibbs = false;
  for (const PanelSection s : rows) {
    if (!p.rows.empty() && !after_gibbs) p.rows.push_back(kind(PanelRow::Kind::gap));
    after_gibbs = s == PanelSection::gibbs;
    switch (s) {
      case PanelSection::matrix: matrix_section(p, a); break;
      case PanelSection::angle_axis: angle_axis_section(p, a); break;
      case PanelSection::gibbs: gibbs_section(p, a); break;
      case PanelSection::residual: rhombus_section(p, a); break;
      case PanelSection::rhombus: rhombus_identities_section(p, a); break;
      case PanelSection::eigenvectors: eigenvectors_section(p, a); break;
      case PanelSection::euler: euler_section(p, options.euler); break;
      case PanelSection::tan_half: tan_half_section(p, a); break;
    }
  }
  if (x.animated()) animation_section(p, x);
  return p;
}

std::vector<PanelSection> fitted_sections(const FigureOptions& o) {
  const FigureElements& e = o.show;
  const auto drawn = [&](PanelSection s) {
    switch (s) {
      case PanelSection::matrix:
      case PanelSection::euler: return true;
      case PanelSection::angle_axis: return e.axis || e.arc;
      case PanelSection::gibbs: return e.axis || (e.d_plus && e.d_minus);
      case PanelSection::residual: return e.d_plus && e.d_minus;
      case PanelSection::rhombus: return e.rhombus || e.d_plus || e.d_minus;
      case PanelSection::eigenvectors: return e.plane || e.eigenbasis;
      case PanelSection::tan_half: return e.projections;
    }
    return true;
  };
  std::vector<PanelSection> out;
  for (const PanelSection s : o.overlay.rows)
    if (drawn(s)) out.push_back(s);
  if (out.empty() && !o.overlay.rows.empty()) out.push_back(o.overlay.rows.front());
  return out;
}

PanelContent build_panel(const core::RotationAnalysis& a, const PanelExtras& x, const FigureOptions& o) {
  OverlayOptions fitted = o.overlay;
  fitted.rows = fitted_sections(o);
  return build_panel(a, x, fitted);
}

const std::vector<std::string_view>& panel_words() {
  static const std::vector<std::string_view> words = {
      txt::A, txt::B, txt::det, txt::orth, txt::phi, txt::omega, txt::b, txt::eq, txt::rad, txt::b_def, txt::B_def,
      txt::lambda1, txt::lambda23, txt::e, txt::eigen_axis, txt::residual, txt::no_point, txt::no_gibbs_pi,
      txt::no_gibbs, txt::b_B, txt::no_axis, txt::half_turn, txt::no_B, txt::t, txt::phi_t, txt::A_t, txt::frame,
      txt::sep, txt::not_rotation, txt::matrix_eq, txt::d_plus, txt::d_minus, txt::dot, txt::perp, txt::norms,
      txt::B_d_plus, txt::is_d_minus, txt::c2, txt::c3, txt::c2_minus_jc3, txt::c2_plus_jc3, txt::of_lambda2,
      txt::of_lambda3, txt::c_cross, txt::no_plane, txt::euler, txt::intrinsic, txt::extrinsic, txt::product, txt::R,
      txt::not_euler, txt::tan_half, txt::tan_ratio, txt::b_norm, txt::infinite_at_pi, txt::over};
  return words;
}

}  // namespace rotviz::render::figure
