// SPDX-License-Identifier: MIT
#pragma once
/// The named elements of a figure (notes §1–3). Every primitive and label of a Figure says
/// which element it belongs to, so that a backend can style, group or report it (an SVG group
/// per element, the layout report's `element`) without knowing how the figure was built.
/// Names are the scene file's [show] keys (figure_options.hpp kElementNames), plus `compare`:
/// the other path's body and point in a path comparison (shown with `body`).

#include <string_view>

namespace rotviz::render::figure {

enum class Element {
  frame,        ///< the triad F at C
  fixed_point,  ///< C
  body,         ///< B in its final pose (A, or A(t) in a frame), with its outline
  ghost,        ///< B in its initial pose
  compare,      ///< path comparison: the other path's body, its point and arrow
  axis,         ///< ω
  point,        ///< P₀, P₁
  v0,
  v1,
  path,         ///< P's circle about ω, and in a frame the part travelled so far
  rhombus,
  d_plus,
  d_minus,
  right_angle,
  plane,        ///< the disc D, its rim, and the curve where D cuts the body
  projections,  ///< v₀*, v₁* and the drop lines P → P*
  arc,          ///< φ in D
  eigenbasis,   ///< c₂, c₃
  half_angle,   ///< §4: v₁* − v₀*, v₁* + v₀* and φ/2 in D
};

/// The scene-file name of `e` ("d_plus", "compare", …).
constexpr std::string_view element_name(Element e) {
  switch (e) {
    case Element::frame: return "frame";
    case Element::fixed_point: return "fixed_point";
    case Element::body: return "body";
    case Element::ghost: return "ghost";
    case Element::compare: return "compare";
    case Element::axis: return "axis";
    case Element::point: return "point";
    case Element::v0: return "v0";
    case Element::v1: return "v1";
    case Element::path: return "path";
    case Element::rhombus: return "rhombus";
    case Element::d_plus: return "d_plus";
    case Element::d_minus: return "d_minus";
    case Element::right_angle: return "right_angle";
    case Element::plane: return "plane";
    case Element::projections: return "projections";
    case Element::arc: return "arc";
    case Element::eigenbasis: return "eigenbasis";
    case Element::half_angle: return "half_angle";
  }
  return "?";
}

}  // namespace rotviz::render::figure
