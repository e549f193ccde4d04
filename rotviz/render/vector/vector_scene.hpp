// SPDX-License-Identifier: MIT
#pragma once
/// The vector backend's input: what one picture shows, as world-space polygons, strokes and
/// labels, with the camera that projects them. Backend-neutral in the sense that matters here:
/// nothing in it is tessellated for a rasteriser (a stroke is a polyline with a width in pixels,
/// a dash pattern and caps; a polygon is a flat face, already lit).
///
/// Pixel sizes are framebuffer pixels (the camera's width × height); the writers map them to
/// points through VectorPage::pt_per_px, so a 1280-px-wide figure is 960 pt wide at 96 dpi.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/camera.hpp"
#include "rotviz/render/figure/element.hpp"

namespace rotviz::render::vector {

/// A flat face, planar to within rounding, drawn filled with `color` (display sRGB, straight
/// alpha: alpha < 1 is real transparency in the file). `group` names the surface it came from:
/// fragments of one group that end up next to each other in drawing order are filled as one
/// path, so the viewer draws no hairline seam between them.
struct Polygon {
  std::vector<glm::vec3> points;  ///< world, ≥ 3, in order around the face
  glm::vec4 color{0, 0, 0, 1};
  std::uint32_t group = 0;
  /// Opaque faces of a tessellated surface whose neighbours differ in colour (a lit tube) get a
  /// same-colour hairline outline (seam_px wide) that closes the viewer's anti-aliasing seams;
  /// 0 for none (translucent faces must not get one: it would darken their edges).
  float seam_px = 0.0f;
  /// A body's face (a Surface's): the hidden parts of strokes with a hidden pen behind it are
  /// drawn over it in that pen (Stroke::hidden); D and the marks hide lines only as faces do.
  bool occludes_lines = false;
  figure::Element element = figure::Element::body;  ///< what it draws (the TikZ writer's comments and colour names)
};

/// A polyline stroked with `width_px`. Dashes are cut into separate pieces in world space before
/// hidden-surface removal (so a dash hidden behind a face is cut like any line).
struct Stroke {
  std::vector<glm::vec3> points;  ///< world, ≥ 2
  glm::vec4 color{0, 0, 0, 1};
  float width_px = 1.0f;
  bool closed = false;
  bool round_caps = true;        ///< round ends and joins (a tube's look); false: butt
  std::vector<float> dash_world;  ///< on, off, on, off … in world lengths; empty: solid
  /// The hidden-line pen (Polyline::hidden; a body's outline): where the stroke lies behind a
  /// face with occludes_lines it is drawn in this colour and width, over that face.
  struct Hidden {
    glm::vec4 color{0, 0, 0, 1};
    float width_px = 1.0f;
  };
  std::optional<Hidden> hidden = std::nullopt;
  figure::Element element = figure::Element::body;
};

/// The font of a text: DejaVu Sans, or DejaVu Sans Mono (the panel's numbers), as the PNG.
enum class TextFont { sans, mono };

/// One piece of a label set in runs (rotviz/render/figure/label_text.hpp): text in one font file
/// at one size, from its baseline origin.
struct TextPiece {
  std::string text;    ///< UTF-8 as the font draws it ("0" for a subscript ₀)
  std::string source;  ///< what it stands for in the label ("₀"): the PDF's text, so pdftotext finds "v₀"
  std::string file;    ///< the font file (rotviz/render/figure/label_font.hpp)
  std::string family;  ///< the label font's family, for SVG's font-family
  bool italic = false, bold = false;
  glm::vec2 origin{0};  ///< framebuffer px, the left end of its baseline
  float size_px = 12.0f;  ///< em size
};
/// A straight stroke of a label (an arrow over a vector, a leader back to the anchor), framebuffer px.
struct TextStroke {
  glm::vec2 a{0}, b{0};
  float width_px = 1.0f;
  float halo_px = -1.0f;  ///< its halo's width each side; negative: the label's
  bool leader = false;    ///< the line back to the anchor (else part of the label's text: an arrow over v)
  std::optional<glm::vec4> color = std::nullopt;  ///< its own colour (a leader's neutral grey); else the label's
};

/// A text label, placed already (the layout is the figure's, rotviz/render/figure/labels.hpp).
struct Label {
  std::string text;      ///< UTF-8 as drawn: "v₀", "d⁺", "ω", …
  glm::vec2 origin{0};   ///< framebuffer px: the left end of the baseline
  float size_px = 12.0f;  ///< the font's em size
  glm::vec4 color{0, 0, 0, 1};
  float halo_px = 0.0f;  ///< width of the background-coloured outline behind the glyphs
  glm::vec4 halo_color{1, 1, 1, 1};
  glm::vec2 box_min{0}, box_max{0};  ///< the placed box (framebuffer px), for LaTeX anchors
  TextFont font = TextFont::sans;
  /// Per code point, the advance in px (the PNG's pixel-snapped glyph advances, so that a
  /// panel line ends where the PNG's does); empty: the font's own.
  std::vector<float> advances;
  /// The mean of (advance − the font's own advance) over the code points: how SVG, whose
  /// renderers do not all take a list of x positions, spreads the text to the same length.
  float letter_spacing_px = 0.0f;
  /// A figure label set in runs: drawn piece by piece (text stays the whole label, for LaTeX);
  /// empty for the panel's texts, drawn as `text` in `font`.
  std::vector<TextPiece> pieces;
  std::vector<TextStroke> strokes;
  figure::Element element = figure::Element::body;  ///< what it names
};

struct VectorScene {
  figure::Camera camera;
  std::vector<Polygon> polygons;
  std::vector<Stroke> strokes;
  std::vector<Label> labels;
  glm::vec3 background{1, 1, 1};
  bool transparent_background = false;
};

}  // namespace rotviz::render::vector
