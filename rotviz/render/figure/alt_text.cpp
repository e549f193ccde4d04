// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/alt_text.hpp"

#include <cmath>
#include <cstdio>

#include "rotviz/core/analysis.hpp"

namespace rotviz::render {
namespace {

/// At most 3 decimals, trailing zeros dropped, no "-0": read aloud, not computed with.
std::string num(double v) {
  if (std::abs(v) < 5e-4) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}
std::string deg(double rad) { return num(rad * 180.0 / M_PI).append("°"); }
// Built by append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
std::string vec(const Eigen::Vector3d& v) {
  std::string s = "(";
  return s.append(num(v.x())).append(", ").append(num(v.y())).append(", ").append(num(v.z())).append(")");
}

/// "a; b; and c" (the items have commas of their own).
std::string listed(const std::vector<std::string>& items) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += i + 1 == items.size() ? (items.size() > 2 ? "; and " : " and ") : "; ";
    s += items[i];
  }
  return s;
}

std::string rotation_sentence(const core::RotationAnalysis& a, const FigureOptions& o) {
  std::string s;
  const double phi = a.angle_rad.value_or(0.0);
  if (!a.axis) s = "The identity rotation: phi = 0°, so there is no axis and every point stays where it is.";
  else if (a.axis_sign_ambiguous.value_or(false))
    s = "A half turn, by phi = " + deg(phi) + " about the axis omega = " + vec(*a.axis) + " (or -omega) through the fixed point C.";
  else s = "A rotation by phi = " + deg(phi) + " about the axis omega = " + vec(*a.axis) + " through the fixed point C.";
  if (o.overlay.euler) {
    const auto& e = *o.overlay.euler;
    s += " It was given as " + e.order + " Euler angles (" + num(e.angles_deg[0]) + "°, " + num(e.angles_deg[1]) + "°, " +
         num(e.angles_deg[2]) + "°).";
  }
  return s;
}

std::string point_sentence(const core::RotationAnalysis& a) {
  if (!a.rhombus) return "";
  const core::Rhombus& r = *a.rhombus;
  return " The point P0 at v0 = " + vec(r.v0) + " goes to P1 at v1 = A v0 = " + vec(r.v1) + ", at the same distance " +
         num(r.v0.norm()) + " from C.";
}

std::string elements_sentence(const core::RotationAnalysis& a, const FigureOptions& o) {
  const FigureElements& e = o.show;
  const bool axis = a.axis.has_value();
  const bool star = a.rhombus && a.rhombus->v0_star && a.rhombus->v1_star;
  std::vector<std::string> shown;
  if (e.body)
    shown.push_back(std::string("the body in its final pose (") + (o.body.opacity < 1.0f ? "see-through" : "opaque") + ")");
  if (e.ghost) shown.push_back("a faint ghost of the body in its initial pose");
  if (e.frame) shown.push_back("the fixed frame's x, y and z axes at C");
  if (e.fixed_point) shown.push_back("the fixed point C");
  if (e.axis && axis) shown.push_back("the rotation axis omega, which the rotation leaves in place");
  if (a.rhombus) {
    if (e.point) shown.push_back("the points P0 and P1");
    if (e.v0 && e.v1) shown.push_back("the arrows v0 and v1 from C, of equal length");
    else if (e.v0) shown.push_back("the arrow v0 from C");
    else if (e.v1) shown.push_back("the arrow v1 from C");
    if (e.path && axis) shown.push_back("the circle about the axis on which P travels");
    if (e.rhombus) shown.push_back("the rhombus with sides v0 and v1");
    const core::Rhombus& r = *a.rhombus;
    if (e.d_plus && e.d_minus) {
      std::string d = "its diagonals d+ = v1 + v0 and d- = v1 - v0, which are perpendicular (d+ · d- = " +
                      num(r.d_plus.dot(r.d_minus)) + ")";
      if (a.cayley_matrix) d += ", with d- = B d+";
      shown.push_back(d);
    } else if (e.d_plus) {
      shown.push_back("the diagonal d+ = v1 + v0");
    } else if (e.d_minus) {
      shown.push_back("the diagonal d- = v1 - v0");
    }
    if (e.right_angle && e.d_plus && e.d_minus) shown.push_back("a right-angle mark where the diagonals cross");
  }
  if (e.plane && axis) shown.push_back("the invariant plane D through C, perpendicular to omega");
  if (e.projections && star) shown.push_back("the projections v0* and v1* of v0 and v1 onto D, with dashed drop lines");
  if (e.arc && star) shown.push_back("the arc of the angle phi from v0* to v1* in D");
  if (e.eigenbasis && a.c2 && a.c3 && axis)
    shown.push_back("the vectors c2 and c3 spanning D, from which the eigenvectors c2 -/+ j c3 of e^(+/-j phi) are made");
  if (shown.empty()) return "";
  std::string s = " Shown: " + listed(shown) + ".";
  if (e.labels) s += " The elements are labelled.";
  return s;
}

std::string panel_sentence(const core::RotationAnalysis& a, const FigureOptions& o) {
  if (!o.overlay.enabled) return "";
  std::vector<std::string> parts;
  const double phi = a.angle_rad.value_or(0.0);
  for (const PanelSection s : fitted_sections(o)) {
    switch (s) {
      case PanelSection::matrix: parts.push_back("the matrix A with det A and its orthogonality residual"); break;
      case PanelSection::angle_axis:
        parts.push_back("phi, omega and the eigenvalues 1 and e^(+/-j phi) on the unit circle");
        break;
      case PanelSection::gibbs:
        if (a.gibbs) parts.push_back("the Gibbs vector b = tan(phi/2) omega = " + vec(*a.gibbs) + " and the Cayley matrix B");
        else parts.push_back("that b and B do not exist for this rotation");
        break;
      case PanelSection::residual: parts.push_back("the residual of d- = B d+"); break;
      case PanelSection::rhombus:
        if (a.rhombus)
          parts.push_back("the rhombus identities with their numbers: d+ · d- = " +
                          num(a.rhombus->d_plus.dot(a.rhombus->d_minus)) + ", |v0| = |v1| = " + num(a.rhombus->v0.norm()) +
                          (a.cayley_matrix ? ", and B d+ = d- = " + vec(a.rhombus->d_minus) : std::string()));
        break;
      case PanelSection::eigenvectors:
        if (a.c2 && a.c3 && a.axis) parts.push_back("c2 = " + vec(*a.c2) + " and c3 = " + vec(*a.c3) + " with their eigenvalues");
        break;
      case PanelSection::euler:
        if (o.overlay.euler) parts.push_back("the Euler angles beside the axis and angle");
        break;
      case PanelSection::tan_half:
        if (a.gibbs && a.rhombus && a.rhombus->v0_star && a.rhombus->v1_star) {
          const Eigen::Vector3d& s0 = *a.rhombus->v0_star;
          const Eigen::Vector3d& s1 = *a.rhombus->v1_star;
          parts.push_back("tan(phi/2) = |v1* - v0*| / |v1* + v0*| = " + num((s1 - s0).norm()) + " / " + num((s1 + s0).norm()) +
                          " = " + num(std::tan(phi / 2)) + " = |b|");
        }
        break;
    }
  }
  if (parts.empty()) return "";
  return " A panel lists " + listed(parts) + ".";
}

}  // namespace

std::string figure_alt_text(const core::RotationAnalysis& a, const FigureOptions& o) {
  return rotation_sentence(a, o) + point_sentence(a) + elements_sentence(a, o) + panel_sentence(a, o);
}

std::string animation_alt_text(const core::RotationAnalysis& a, const FigureOptions& o, const AnimationAltText& m) {
  std::string s = "An animation of " + std::to_string(m.frame_count) + (m.frame_count == 1 ? " frame" : " frames") +
                  " at " + num(m.fps) + " frames per second: ";
  if (m.euler_steps) s += "the body makes the three elementary Euler turns one after the other, then the same turn about one axis";
  else s += "the body turns from its initial pose to A along the " + m.path + " path";
  if (!m.compare.empty()) s += ", beside a tinted body on the " + m.compare + " path";
  if (m.orbit_deg != 0) s += ", while the camera turns " + num(m.orbit_deg) + "° about z";
  s += ".";
  if (!m.stage_captions.empty()) {
    s += " In " + std::to_string(m.stage_captions.size()) + " steps: ";
    for (std::size_t i = 0; i < m.stage_captions.size(); ++i)
      s += std::to_string(i + 1) + ") " + m.stage_captions[i] + (i + 1 == m.stage_captions.size() ? "." : "; ");
  }
  return s + " The last frame: " + figure_alt_text(a, o);
}

std::string frame_alt_text(const core::RotationAnalysis& a, const FigureOptions& o, const AnimationAltText& m,
                           const PanelExtras& f) {
  std::string s = f.frame_index ? "Frame " + std::to_string(*f.frame_index + 1) + " of " + std::to_string(m.frame_count) +
                                      " of an animation"
                                : std::string("A view along the path of an animation");
  if (f.t) s += ", t = " + num(*f.t);
  if (f.angle_t_rad) s += ": the body has turned by phi(t) = " + deg(*f.angle_t_rad);
  if (a.angle_rad && a.axis) s += " of " + deg(*a.angle_rad);
  if (!m.path.empty() && !m.euler_steps) s += " along the " + m.path + " path";
  if (f.compare_angle_rad && !f.compare_name.empty()) s += ", the " + f.compare_name + " body by " + deg(*f.compare_angle_rad);
  s += ".";
  if (!f.caption.empty()) s += " Step: " + f.caption + ".";
  return s + " " + figure_alt_text(a, o);
}

}  // namespace rotviz::render
