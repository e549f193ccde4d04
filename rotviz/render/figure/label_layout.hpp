// SPDX-License-Identifier: MIT
#pragma once
/// The labels of a figure laid out once, for every backend: each label set in runs
/// (label_text.hpp) measured in the label font's files (font_metrics.hpp), placed
/// (labels.hpp place_figure_labels), and given as what is drawn — glyph runs at their baseline
/// origins, the arrows over vectors, the halo and the leader. The PNG (gl/overlay.cpp) stamps
/// it with ImGui, the vector files (vector/from_figure.cpp) draw it with cairo and SVG: both
/// receive this, so they agree by construction (tests/render/label_layout_test.cpp).
///
/// Design (README "Labels"): a label is drawn in its element's ink; its halo is thin (about
/// 0.07 em) and in the colour of what lies behind the label — the nearest surface under it
/// (label_background), lightened or darkened towards the picture's background only as far as
/// the ink needs for kHaloInkContrast — not an opaque sticker of the page's colour. A leader is
/// a thin line in a neutral grey (never the element's colour), at most kMaxLeaderHeights × the
/// label's height, crossing no other element's line.
/// Pixels: framebuffer pixels, x right, y down.

#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_memory.hpp"
#include "rotviz/render/figure/label_text.hpp"
#include "rotviz/render/figure/labels.hpp"

namespace rotviz::render::figure {

/// The contrast a halo keeps against its label's ink (above WCAG's 4.5, for the anti-aliased
/// rim of the glyphs).
inline constexpr double kHaloInkContrast = 5.5;

/// One piece of a run: text of one font file at one size, from its baseline origin.
struct LabelGlyphRun {
  std::string text;    ///< UTF-8 as the font draws it ("0" for a subscript ₀)
  std::string source;  ///< what it stands for in the label ("₀")
  std::string file;    ///< the font file (label_font.hpp)
  LabelFace face = LabelFace::italic;
  bool script = false;  ///< a sub- or superscript (kScriptScale of the size)
  float size_px = 0.0f;  ///< em
  glm::vec2 origin{0.0f};  ///< the left end of its baseline
};

/// A straight stroke: an arrow over a vector's letter (three per arrow), or a leader.
struct LabelLine {
  glm::vec2 a{0.0f}, b{0.0f};
  float width_px = 1.0f;
};

struct LaidOutLabel {
  bool drawn = false;
  const char* reason = nullptr;  ///< why not drawn (LabelPlacement::reason)
  Rect box;                      ///< the label with its halo; empty when not drawn
  glm::vec2 anchor{0.0f};
  glm::vec2 baseline{0.0f};  ///< the left end of the label's baseline
  float size_px = 0.0f;      ///< the label's em
  glm::vec4 ink{0, 0, 0, 1};   ///< the text and its arrows
  glm::vec4 halo{1, 1, 1, 1};  ///< the halo's colour (alpha: the label's fade)
  float halo_px = 1.0f;        ///< how far the halo reaches around each glyph
  std::vector<LabelGlyphRun> runs;
  std::vector<LabelLine> marks;  ///< the arrows over vectors
  std::optional<LabelLine> leader;
  glm::vec4 leader_color{0.5f, 0.5f, 0.5f, 1.0f};
};

struct FigureLabels {
  std::vector<LaidOutLabel> labels;  ///< Figure::labels order
  /// The memory a next animation frame is laid out with (label_memory.hpp).
  LabelMemory memory;
};

/// Lays out `figure`'s labels (none when it has none), around the panel (Figure::panel_reserve)
/// and, in an animation, from the previous frame's places (Figure::label_memory). Throws
/// LabelFontError when the label font cannot be used.
FigureLabels lay_out_labels(const Figure& figure);

/// The colour behind a label's box in `figure`, before labels: the surfaces whose projection
/// covers the box's centre, composited front over back in their (unlit) colours and alphas over
/// the picture's background, the disc D included.
glm::vec3 label_background(const Figure& figure, const Rect& box);

}  // namespace rotviz::render::figure
