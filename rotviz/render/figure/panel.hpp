// SPDX-License-Identifier: MIT
#pragma once
/// The panel as content: what the analysis panel of a figure says, row by row, with no font,
/// colour or pixel in it. A backend sets it: rotviz/render/gl/overlay.cpp with Dear ImGui, a
/// vector backend as text and paths.
///
/// Every value is read from core's RotationAnalysis, none recomputed:
///   A (3 rows), det A, ‖AᵀA − I‖_F, φ in degrees and radians, ω, λ₁ = 1, λ₂,₃ = e^{±jφ} with the
///   eigenvalue circle beside them, b = tan(φ/2) ω, B = (A − I)(A + I)⁻¹ (3 rows), and the
///   residual ‖d⁻ − B d⁺‖ (check "d_minus_eq_B_d_plus"). Where a value does not exist the panel
///   says so: "b, B: do not exist at φ = π", "ω: undefined at φ = 0", no point → no residual.
///   An animation frame adds t, frame k/(N − 1), φ(t) (of both paths when compared), A(t), and a
///   timeline bar with the stage caption (PanelExtras).
/// Numbers are formatted here, once: a typographic minus (U+2212), no "−0.000", small
/// residuals as "4.4 × 10" with the exponent "−17" raised (kPanelNumberGlyphs lists every
/// character a number can have).

#include <array>
#include <complex>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "rotviz/render/figure/figure_options.hpp"

namespace rotviz::core {
struct RotationAnalysis;
}

namespace rotviz::render::figure {

/// The longest stage caption, in characters (code points): one line of the panel.
inline constexpr std::size_t kMaxCaptionChars = 48;

/// The panel's animation block (frames of `rotviz animate`); each part is printed when set.
struct PanelExtras {
  std::optional<double> t;            ///< path parameter t ∈ [0, 1]
  std::optional<double> angle_t_rad;  ///< φ(t), the angle of the pose A(t) drawn
  std::optional<int> frame_index;     ///< k, 0-based; printed as "frame k/(N − 1)" with frame_count N
  std::optional<int> frame_count;     ///< N ≥ 1
  std::string path_name;              ///< printed after φ(t): "geodesic", "Cayley"
  std::optional<double> compare_angle_rad;  ///< path comparison: φ(t) of the other path
  std::string compare_name;           ///< and its name
  std::optional<Eigen::Matrix3d> pose;  ///< A(t), printed as a matrix
  std::optional<double> progress;     ///< u ∈ [0, 1]: the timeline bar
  std::vector<double> stage_starts;   ///< u where each stage begins: ticks on the bar
  std::string caption;                ///< the current stage's caption, under the bar
  bool animated() const { return t || angle_t_rad || (frame_index && frame_count) || pose || progress; }
};

/// How a run of panel text is set.
enum class SpanStyle {
  name,         ///< a symbol or word naming a value ("det A", "φ", "frame"): text font, text colour
  word,         ///< connecting text (" = ", "e"): text font, text colour
  number,       ///< a formatted number or vector: the number (monospaced) font
  note,         ///< an explanation ("do not exist at φ = π", " rad"): text font, muted colour
  superscript,  ///< raised, small ("±jφ" of e^{±jφ}, the exponent of "× 10"), text colour
};

struct Span {
  SpanStyle style;
  std::string text;  ///< UTF-8
  /// A gap of 0.9 em before the span (else it follows the previous span directly).
  bool spaced = false;
};

/// The unit circle of the eigenvalues, drawn beside the rows of φ, ω and λ: the axes, the
/// circle, the arc from 1 to e^{+jφ} (in the figure's arc colour) and the three eigenvalues as
/// dots (λ₁ = 1 on top), labelled φ on the arc's bisector when φ ≥ kLabelMinRad.
struct EigenCircle {
  static constexpr double kLabelMinRad = 0.4;
  std::array<std::complex<double>, 3> eigenvalues;  ///< 1, e^{+jφ}, e^{−jφ} (core's order)
  double angle_rad = 0.0;                           ///< φ
  bool labelled() const { return angle_rad >= kLabelMinRad; }
};

/// The timeline of an animation frame: a bar from u = 0 to 1 filled to `progress`, a tick at
/// each stage start > 0, and the stage caption under it (wrapped to the bar's width).
struct Timeline {
  double progress = 0.0;  ///< clamped to [0, 1]
  std::vector<double> stage_starts;
  std::string caption;
};

/// One row of the panel.
struct PanelRow {
  enum class Kind {
    field,      ///< `lead`, then (when `value` is not empty) `value` at the value column
    matrix,     ///< `lead` = the name; three rows of numbers in brackets at the value column,
                ///< the name and " =" on the middle row, `note` after the middle row
    gap,        ///< vertical space between blocks
    separator,  ///< a horizontal rule (before the animation block)
    timeline,   ///< the timeline bar and caption
    group,      ///< `group` set as one block, with `circle` (when set) to its right, as tall
  };
  Kind kind = Kind::field;
  std::vector<Span> lead;   ///< field: from the left edge (the name, or a whole line of spans)
  std::vector<Span> value;  ///< field: at the value column
  std::array<std::string, 3> matrix;  ///< matrix: each row's three numbers, formatted
  std::string note;                   ///< matrix: empty for none
  std::optional<Timeline> timeline;   ///< timeline
  std::vector<PanelRow> group;        ///< group: the rows of φ, ω, λ₁, λ₂,₃
  std::optional<EigenCircle> circle;  ///< group: beside them
  /// Kept in the panel's compact form (a small image): A, φ, ω, each section's headline, t, φ(t),
  /// the timeline (rotviz/render/figure/panel_layout.hpp).
  bool essential = false;
};

struct PanelContent {
  std::vector<PanelRow> rows;
  /// The names whose widest sets the value column ("det A", "‖AᵀA − I‖", …, "b, B").
  std::vector<std::string> column_names;
};

/// The panel for `analysis` (any 3×3 matrix: a reflection or a non-orthogonal one gets its
/// matrix, det and ‖AᵀA − I‖ and "not a rotation") and, for an animation frame, `extras`, with
/// the sections `options.rows` in that order (the default: matrix, angle_axis, gibbs, residual):
///   rhombus       §2: d⁺, d⁻, d⁺ · d⁻ (≈ 0), |v₀| = |v₁|, B d⁺ (= d⁻), each computed here from
///                 the analysis's rhombus and B;
///   eigenvectors  §3: c₂, c₃, the eigenvectors c₂ ∓ j c₃ of λ₂,₃ = e^{±jφ}, |c₂ × c₃ − ω|;
///   euler         §3.1: options.euler (the order and angles given) and the product A = R R R;
///   tan_half      §4: tan(φ/2) from φ, |v₁* − v₀*| / |v₁* + v₀*| from the projections, |b|.
PanelContent build_panel(const core::RotationAnalysis& analysis, const PanelExtras& extras = {},
                         const OverlayOptions& options = {});

/// The sections of `options.overlay.rows` that fit the figure: a panel names nothing the figure
/// lacks. residual (‖d⁻ − B d⁺‖) needs d⁺ and d⁻ drawn; gibbs (b = tan(φ/2) ω, B d⁺ = d⁻) the
/// axis or both diagonals; angle_axis (φ, ω, λ) the axis or the arc φ; rhombus the rhombus or a
/// diagonal; tan_half the projections v₀*, v₁*; eigenvectors the disc D or c₂, c₃. The matrix
/// (and a section named alone) always stays: the panel is never empty.
std::vector<PanelSection> fitted_sections(const FigureOptions& options);
/// The panel of a figure drawn with `options`: build_panel with fitted_sections.
PanelContent build_panel(const core::RotationAnalysis& analysis, const PanelExtras& extras, const FigureOptions& options);

/// Every literal the panel prints (fonts build their glyph ranges from these).
const std::vector<std::string_view>& panel_words();
/// Every character a formatted number of the panel can contain.
inline constexpr const char* kPanelNumberGlyphs = "0123456789.,()−+±×°/∞ j";
/// Every character of a superscript: e^{±jφ}, exponents of ten, the φ of the eigenvalue circle.
inline constexpr const char* kPanelSuperscriptGlyphs = "±jφ−0123456789";

/// Number formatting shared by every backend's panel: fixed point, `width` wide (sign
/// included), `decimals` places, typographic minus, −0 prints as 0.
std::string format_fixed(double v, int width, int decimals);

}  // namespace rotviz::render::figure
