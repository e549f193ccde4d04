// SPDX-License-Identifier: MIT
#pragma once
/// How a label is set, as in the notes: a label text ("v₀*", "d⁺", "φ(t)", "Cayley") becomes
/// runs of one face and size — single letters in italic, digits, signs and words upright,
/// sub- and superscripts (₀, ⁺, *) smaller and shifted, as TeX sets $\vec{v}_0^*$. Each backend
/// measures the runs in its own font engine (set_label takes the measurement), so the PNG and
/// the vector files place the same runs and get boxes of the same size.
/// Pure CPU, no fonts: tested directly (tests/render/figure/label_text_test.cpp).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rotviz::render::figure {

/// How the vectors of the notes (v, d, ω, c) are marked: an arrow over the letter (the notes
/// write \vec{v}_0), bold italic, or plain italic.
enum class VectorDecoration { plain, arrow, bold };

/// "plain", "arrow", "bold" ↔ VectorDecoration; nullopt for any other name.
std::optional<VectorDecoration> parse_vector_decoration(std::string_view name);
const char* vector_decoration_name(VectorDecoration d);

/// The faces a label uses.
enum class LabelFace { italic, upright, bold_italic };
inline constexpr int kLabelFaceCount = 3;

/// One run: text in one face at one size.
struct LabelRun {
  std::string text;  ///< UTF-8, as the font should draw it (subscript ₀ becomes "0", ⁻ becomes "−")
  std::string source;  ///< the label's own characters it stands for ("₀")
  LabelFace face = LabelFace::italic;
  bool script = false;  ///< a sub- or superscript: kScriptScale of the size, upright
  float rise = 0.0f;    ///< baseline shift up, as a fraction of the label size (negative: down)
  bool arrow = false;   ///< an arrow over it (a vector with VectorDecoration::arrow)
};

/// Script size and shifts, as fractions of the label size (its em).
inline constexpr float kScriptScale = 0.7f;
inline constexpr float kSubscriptDrop = 0.16f;
inline constexpr float kSuperscriptRise = 0.36f;
/// The box of a label's line above and below its baseline, in em: TeX's strut (0.7, 0.3), a
/// little tighter (a font's own ascent and descent make room for accents a label never has).
inline constexpr float kLabelAscent = 0.74f;
inline constexpr float kLabelDescent = 0.24f;

/// The runs of `label` (any text: unknown characters go upright, as they are).
std::vector<LabelRun> label_runs(std::string_view label, VectorDecoration decoration);

/// What a backend measures of one run at `size` (its em: the label's, or kScriptScale of it for
/// a script): its advance and the height of its ink above the
/// baseline, in pixels.
struct RunMetrics {
  float advance = 0.0f;
  float ink_top = 0.0f;
};
using MeasureRun = std::function<RunMetrics(const LabelRun& run, float size)>;

/// A run placed: x from the label's left edge, baseline shift in pixels (up positive).
struct SetRun {
  LabelRun run;
  float x = 0.0f;
  float rise_px = 0.0f;
  float size = 0.0f;
};
/// An arrow over a run: from x0 to x1 at `height` px above the baseline, head at x1.
struct OverArrow {
  float x0 = 0.0f, x1 = 0.0f, height = 0.0f;
  float head = 0.0f;       ///< length of the head's barbs
  float thickness = 1.0f;  ///< stroke width
};
/// A label set: its runs and arrows, its width, and how far it reaches above and below the
/// baseline (the box is width × (above + below)).
struct SetLabel {
  std::vector<SetRun> runs;
  std::vector<OverArrow> arrows;
  float width = 0.0f, above = 0.0f, below = 0.0f;
};

/// Sets `runs` at `size` px (the label font's em), the line reaching `ascent` above and
/// `descent` below the baseline (both ≥ 0; kLabelAscent, kLabelDescent × size): scripts after a letter, a superscript after
/// a subscript stacked over it (v₀*), an arrow over each arrow run, clear of its ink.
SetLabel set_label(const std::vector<LabelRun>& runs, float size, float ascent, float descent,
                   const MeasureRun& measure);

}  // namespace rotviz::render::figure
