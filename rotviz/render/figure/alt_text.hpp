// SPDX-License-Identifier: MIT
#pragma once
/// Alt text: a figure described in words, for readers who cannot see it (WCAG 2.1 AA
/// asks it of course material). Backend-neutral: the PNG carries it as its Description text
/// chunk, the SVG as <desc>, the PDF as its Subject; `--alt-text` prints it.
///
/// It says, in this order: the rotation (angle and axis, and the Euler angles when it was given
/// so), the point v₀ and where it goes, each element drawn and what it shows, the elements an
/// opaque body hides wholly, the labels printed, and what the panel lists. It is made from what
/// the backend drew (DrawnFigure: the figure's primitives, its label layout's drawn/reason),
/// never from what the scene asked for: a label left out or an arc inside the opaque box is not
/// claimed. Numbers are rounded to 3 decimals
/// (the text is read aloud, not computed with). Symbols are spelled in ASCII — phi, omega, v0,
/// d+, v1*, a hyphen for minus — which every screen reader speaks, where many skip subscript
/// and superscript characters; only "°" (spoken "degrees") is not ASCII.

#include <string>
#include <vector>

#include "rotviz/render/figure/element.hpp"
#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/render/figure/panel.hpp"

namespace rotviz::core {
struct RotationAnalysis;
}

namespace rotviz::render::figure {

struct Figure;
struct FigureLabels;

/// What a backend drew of one figure: what its alt text describes.
struct DrawnFigure {
  std::vector<Element> elements;  ///< with a primitive and seen, in first-drawn order
  std::vector<Element> hidden;    ///< with a primitive, but wholly behind an opaque body
  std::vector<std::string> labels;  ///< the labels printed, in ASCII ("v0", "d+", "phi"), figure order
  bool panel = false;               ///< the panel was drawn
  bool has(Element e) const;
};

/// What `figure` draws with its labels laid out as `labels` (lay_out_labels): an element with a
/// label is hidden when its label's reason is "hidden" (visibility.hpp move_hidden_anchors), one
/// without a label when element_hidden says so.
DrawnFigure drawn_figure(const Figure& figure, const FigureLabels& labels);

/// A still figure of `analysis` (A and v₀) drawn with `options`, as `drawn`.
std::string figure_alt_text(const core::RotationAnalysis& analysis, const FigureOptions& options,
                            const DrawnFigure& drawn);

/// What an animation is, for its description as a whole and the start of each frame's.
struct AnimationAltText {
  int frame_count = 1;
  double fps = 30;
  std::string path;                          ///< "geodesic", "Cayley": how A(t) goes from I to A
  std::string compare;                       ///< the other path drawn beside it, or empty
  double orbit_deg = 0;                      ///< the camera's turn about z over the animation
  std::vector<std::string> stage_captions;   ///< a staged animation's captions, in order
  bool euler_steps = false;                  ///< the motion plays the three Euler turns, then φ about ω
};

/// The animation as a whole: its frames and motion, then its last frame (drawn as `last`) as a still.
std::string animation_alt_text(const core::RotationAnalysis& analysis, const FigureOptions& options,
                               const AnimationAltText& animation, const DrawnFigure& last);

/// One frame: "Frame k of N …" (k = frame.frame_index + 1; without an index, as in the explorer:
/// "A view along the path …") with t, φ(t) and the stage caption (from `frame`), then the
/// figure (drawn as `drawn`) as a still.
std::string frame_alt_text(const core::RotationAnalysis& analysis, const FigureOptions& options,
                           const AnimationAltText& animation, const PanelExtras& frame, const DrawnFigure& drawn);

}  // namespace rotviz::render::figure
