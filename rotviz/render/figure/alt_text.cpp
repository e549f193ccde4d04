// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/alt_text.hpp"

#include <cmath>
#include <cstdio>

#include <algorithm>

#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"
#include "rotviz/render/figure/visibility.hpp"

namespace rotviz::render::figure {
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

/// "a; b; and c" (the items have commas of their own), or with `comma` "a, b and c".
std::string listed(const std::vector<std::string>& items, bool comma = false) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) s += i + 1 == items.size() ? (items.size() > 2 && !comma ? "; and " : " and ") : comma ? ", " : "; ";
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

/// A label's text spelled in ASCII, as a screen reader speaks it: "v₀*" → "v0*", "ω" → "omega".
std::string spoken(std::string text) {
  static const std::pair<const char*, const char*> kSpelled[] = {
      {"₀", "0"}, {"₁", "1"}, {"₂", "2"}, {"₃", "3"}, {"⁺", "+"}, {"⁻", "-"}, {"ω", "omega"}, {"φ", "phi"}};
  for (const auto& [glyph, ascii] : kSpelled)
    for (std::size_t at = text.find(glyph); at != std::string::npos; at = text.find(glyph, at))
      text.replace(at, std::string(glyph).size(), ascii);
  return text;
}

/// How an element hidden inside or behind the opaque body is named.
const char* hidden_name(Element e) {
  switch (e) {
    case Element::frame: return "the axes x, y and z";
    case Element::fixed_point: return "the fixed point C";
    case Element::axis: return "the axis omega";
    case Element::point: return "the points P0 and P1";
    case Element::v0: return "the arrow v0";
    case Element::v1: return "the arrow v1";
    case Element::path: return "the circle on which P travels";
    case Element::rhombus: return "the rhombus";
    case Element::d_plus: return "the diagonal d+";
    case Element::d_minus: return "the diagonal d-";
    case Element::right_angle: return "the right-angle mark";
    case Element::plane: return "the rim of the plane D";
    case Element::projections: return "the projections v0* and v1*";
    case Element::arc: return "the arc phi";
    case Element::eigenbasis: return "the vectors c2 and c3";
    case Element::body:
    case Element::ghost:
    case Element::compare: break;
  }
  return "the body";
}

std::string elements_sentence(const core::RotationAnalysis& a, const FigureOptions& o, const DrawnFigure& d) {
  std::vector<std::string> shown;
  if (d.has(Element::body))
    shown.push_back(std::string("the body in its final pose (") + (o.body.opacity < 1.0f ? "see-through" : "opaque") + ")");
  if (d.has(Element::compare)) shown.push_back("a tinted body on the other path");
  if (d.has(Element::ghost)) shown.push_back("a faint ghost of the body in its initial pose");
  if (d.has(Element::frame)) shown.push_back("the fixed frame's x, y and z axes at C");
  if (d.has(Element::fixed_point)) shown.push_back("the fixed point C");
  if (d.has(Element::axis)) shown.push_back("the rotation axis omega, which the rotation leaves in place");
  if (a.rhombus) {
    if (d.has(Element::point)) shown.push_back("the points P0 and P1");
    if (d.has(Element::v0) && d.has(Element::v1)) shown.push_back("the arrows v0 and v1 from C, of equal length");
    else if (d.has(Element::v0)) shown.push_back("the arrow v0 from C");
    else if (d.has(Element::v1)) shown.push_back("the arrow v1 from C");
    if (d.has(Element::path)) shown.push_back("the circle about the axis on which P travels");
    if (d.has(Element::rhombus)) shown.push_back("the rhombus with sides v0 and v1");
    const core::Rhombus& r = *a.rhombus;
    if (d.has(Element::d_plus) && d.has(Element::d_minus)) {
      std::string s = "its diagonals d+ = v1 + v0 and d- = v1 - v0, which are perpendicular (d+ · d- = " +
                      num(r.d_plus.dot(r.d_minus)) + ")";
      if (a.cayley_matrix) s += ", with d- = B d+";
      shown.push_back(s);
    } else if (d.has(Element::d_plus)) {
      shown.push_back("the diagonal d+ = v1 + v0");
    } else if (d.has(Element::d_minus)) {
      shown.push_back("the diagonal d- = v1 - v0");
    }
    if (d.has(Element::right_angle))
      shown.push_back(d.has(Element::d_plus) && d.has(Element::d_minus)
                          ? "a right-angle mark where the diagonals cross"
                          : "a right-angle mark where the diagonals d+ and d-, not drawn, would cross");
  }
  if (d.has(Element::plane)) shown.push_back("the invariant plane D through C, perpendicular to omega");
  if (d.has(Element::projections)) shown.push_back("the projections v0* and v1* of v0 and v1 onto D, with dashed drop lines");
  if (d.has(Element::arc)) shown.push_back("the arc of the angle phi from v0* to v1* in D");
  if (d.has(Element::eigenbasis))
    shown.push_back("the vectors c2 and c3 spanning D, from which the eigenvectors c2 -/+ j c3 of e^(+/-j phi) are made");
  std::string s;
  if (!shown.empty()) s += " Shown: " + listed(shown) + ".";
  if (!d.hidden.empty()) {
    std::vector<std::string> hidden;
    for (const Element e : d.hidden) hidden.push_back(hidden_name(e));
    s += " Hidden inside or behind the opaque body, so not seen: " + listed(hidden) + ".";
  }
  if (!d.labels.empty()) s += " Labelled: " + listed(d.labels, true) + ".";
  return s;
}

std::string panel_sentence(const core::RotationAnalysis& a, const FigureOptions& o, const DrawnFigure& d) {
  if (!d.panel) return "";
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

bool DrawnFigure::has(Element e) const { return std::find(elements.begin(), elements.end(), e) != elements.end(); }

DrawnFigure drawn_figure(const Figure& fig, const FigureLabels& laid) {
  DrawnFigure d;
  d.panel = fig.panel_style.has_value();  // set only when the panel is on and fits
  for (const Element e : fig.elements()) {
    bool labelled = false, hidden = false;
    for (std::size_t i = 0; i < fig.labels.size(); ++i) {
      if (fig.labels[i].element != e) continue;
      labelled = true;
      hidden = hidden || (i < laid.labels.size() && laid.labels[i].reason && std::string(laid.labels[i].reason) == "hidden");
    }
    if (!labelled) hidden = element_hidden(fig, e);
    (hidden ? d.hidden : d.elements).push_back(e);
  }
  for (std::size_t i = 0; i < fig.labels.size() && i < laid.labels.size(); ++i)
    if (laid.labels[i].drawn) d.labels.push_back(spoken(fig.labels[i].text));
  return d;
}

std::string figure_alt_text(const core::RotationAnalysis& a, const FigureOptions& o, const DrawnFigure& d) {
  return rotation_sentence(a, o) + point_sentence(a) + elements_sentence(a, o, d) + panel_sentence(a, o, d);
}

std::string animation_alt_text(const core::RotationAnalysis& a, const FigureOptions& o, const AnimationAltText& m,
                               const DrawnFigure& last) {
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
  return s + " The last frame: " + figure_alt_text(a, o, last);
}

std::string frame_alt_text(const core::RotationAnalysis& a, const FigureOptions& o, const AnimationAltText& m,
                           const PanelExtras& f, const DrawnFigure& drawn) {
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
  return s + " " + figure_alt_text(a, o, drawn);
}

}  // namespace rotviz::render::figure
