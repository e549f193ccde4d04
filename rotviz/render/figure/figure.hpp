// SPDX-License-Identifier: MIT
#pragma once
/// Figure: what one picture shows, as semantic primitives in world coordinates
/// (rotviz/render/figure/primitives.hpp), labels with anchors and priorities, the camera and
/// the colours — built from core's analysis (through rotviz/render/figure/eigen_glm.hpp's
/// FigureInput) and FigureOptions. Backend-neutral and CPU only: rotviz/render/gl tessellates
/// it, a vector backend strokes and fills it.
///
/// Geometry follows notes §1–3 (C = origin):
///   v₁ = A v₀, d⁺ = v₁ + v₀ from C, d⁻ = v₁ − v₀ from P₀; d⁺ ⟂ d⁻ cross at d⁺/2 (right-angle mark);
///   D = {x : ω·x = 0}; v* = v − (ω·v)ω; the arc φ runs in D from v₀* to v₁* in the positive sense
///   about ω (A c₂ = c₂ cos φ + c₃ sin φ, eq. (15)); the path of P is the circle about ω through
///   P₀ at height ω·v₀.
/// Sizes: line widths, arrowheads and dots are Lengths from a width in pixels (StyleOptions)
/// and Camera::world_per_pixel, so they keep their pixel size at any output size.

#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/figure/camera.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"
#include "rotviz/render/figure/element.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/label_memory.hpp"
#include "rotviz/render/figure/palette.hpp"
#include "rotviz/render/figure/panel_layout.hpp"
#include "rotviz/render/figure/primitives.hpp"

namespace rotviz::render::figure {

enum class LabelId { v0, v1, d_plus, d_minus, omega, phi, plane, fixed_point, c2, c3, v0_star, v1_star, x, y, z, compare, half_phi };
// An animation's label memory has one place per LabelId (a new id past its array read beyond it).
static_assert(static_cast<int>(LabelId::half_phi) + 1 == kLabelIdCount, "label_memory.hpp kLabelIdCount");

/// Where a label belongs: a backend places `text` near the screen position of `world`,
/// pushed off the element along the screen projection of `away` (zero: no preference)
/// (rotviz/render/figure/labels.hpp place_figure_labels).
struct LabelAnchor {
  LabelId id;
  const char* text;  ///< UTF-8: "v₀", "v₁", "d⁺", "d⁻", "ω", "φ", "D", "C", "c₂", "c₃", "v₀*", "v₁*", "x", "y", "z"
  glm::vec3 world;
  glm::vec3 away;
  glm::vec3 color;   ///< the element's colour (labels take it by default)
  float alpha = 1.0f;  ///< < 1 while the element fades in (staged animations)
  Element element = Element::body;  ///< the element it names
  int priority = 0;                 ///< placement order, lower first (label_priority)
  /// Its element is wholly hidden behind an opaque body (visibility.hpp move_hidden_anchors):
  /// not drawn. (A label whose anchor alone is hidden has been moved to a visible point.)
  bool hidden = false;
};

struct Figure {
  /// Everything drawn, in drawing order: surfaces (bodies), lines, arcs, arrows, dots and the
  /// disc D. Empty parts are never emitted (no zero-length arrow, no arc at φ = 0).
  std::vector<Primitive> primitives;
  std::vector<LabelAnchor> labels;  ///< empty when options.show.labels is false
  Camera camera;             ///< for the framebuffer (output size × supersample)
  Palette palette;
  bool transparent_background = false;
  int supersample = 1;
  float line_width_px = 3.0f;   ///< framebuffer pixels (output pixels × supersample)
  float label_font_px = 22.0f;  ///< framebuffer pixels
  std::string label_typeface = "STIXGeneral";  ///< StyleOptions::label_typeface
  VectorDecoration vector_decoration = VectorDecoration::plain;  ///< StyleOptions::vector_decoration
  /// The panel's scale (its sizes at a 720 px image × this): overlay_panel_placement's.
  float overlay_scale = 1.0f;
  /// The framebuffer pixels kept clear for the overlay panel (overlay_panel_reserve), which
  /// auto-fit framed the figure around; nullopt when the panel is off.
  std::optional<PixelRect> panel_reserve;
  /// The panel was asked for but left out: it does not fit beside the figure at kMinTextPx
  /// (a 320×180 image). Backends draw no panel; the app says so.
  bool panel_left_out = false;
  /// How the panel is set (overlay_panel_placement chose it): every backend lays the panel out
  /// in this style with place_panel; nullopt when there is no panel.
  std::optional<PanelStyle> panel_style;
  float panel_edge = 0.0f;  ///< the panel's distance from the picture's edges, framebuffer px
  /// The previous animation frame's label places (FigureInput::label_memory).
  std::optional<LabelMemory> label_memory;

  /// The elements that have at least one primitive, in first-drawn order.
  std::vector<Element> elements() const;
  /// The disc D, when drawn.
  const Disc* plane() const;
};

/// The smallest text drawn, in output pixels: labels and the panel's words and numbers
/// (StyleOptions::label_font_px may ask for less explicitly).
inline constexpr float kMinTextPx = 11.0f;

/// Where the panel goes, how large it is and how it is set (framebuffer pixels). The text's em
/// follows the smaller image side (15 px at 720 px; × kWideTextBoost at 16:9 and wider) ×
/// OverlayOptions::scale, never below
/// kMinTextPx; the style is the largest (text size, then one, two or three columns, then the
/// compact form with fewer rows: choose_panel_style) whose layout takes at most
/// panel_area_share of the image and leaves the figure (of its shape on screen) room to fill 75 %
/// of the image's width or height beside or below it. nullopt when the panel is off or not even one compact row fits
/// (overlay_panel_left_out).
struct PanelPlacement {
  PixelRect box;  ///< overlay_panel_reserve: the panel's box (with a little spare) and its edge
  float scale = 1.0f;  ///< the panel's em / 15 px
  PanelStyle style;
  float edge = 0.0f;
};
/// `figure_aspect`: the figure's width / height on screen (build_figure measures it; 1 when not known).
std::optional<PanelPlacement> overlay_panel_placement(const FigureOptions& options, const FigureInput& input,
                                                      float figure_aspect = 1.0f);
/// The panel is enabled but the image is too small for it at a legible size.
bool overlay_panel_left_out(const FigureOptions& options, const FigureInput& input);

/// The box the panel will cover in a framebuffer of this figure of `input` (output size ×
/// supersample): the layout (panel_layout.hpp) of its content — for an animation frame with the
/// widest extras — with a little spare and the edge: auto-fit frames the figure beside it.
/// nullopt when the panel is off.
std::optional<PixelRect> overlay_panel_reserve(const FigureOptions& options, const FigureInput& input);

/// Throws std::invalid_argument naming the field when an option is out of its documented range.
void validate(const FigureOptions& options);

/// The panel of `content` laid out in the figure's style, in the corner of its reserve: what every
/// backend draws.
PanelLayout place_panel(const Figure& figure, const PanelContent& content);

/// Builds the figure. `body` is make_body(options.body) (a backend may cache it across frames).
Figure build_figure(const FigureInput& input, const FigureOptions& options, const BodyGeometry& body);

}  // namespace rotviz::render::figure
