// SPDX-License-Identifier: MIT
#pragma once
/// A glyph run: text in one font file, face and size, every glyph at the x the layout gave it.
/// What a layout in rotviz/render/figure hands a backend to draw (panel_layout.hpp): gl stamps
/// each glyph of `text` at origin + (x[i], 0) from its atlas, a vector writer sets the glyphs
/// at the same places; neither measures or moves them.

#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render::figure {

struct GlyphRun {
  std::string text;    ///< UTF-8 as the font draws it ("0" for a subscript ₀)
  std::string source;  ///< what it stands for ("₀"): a PDF's text, so a search finds "λ₁"
  std::string file;    ///< the font file (rotviz/render/figure/label_font.hpp: the face's, or a fallback)
  LabelFace face = LabelFace::upright;
  bool script = false;     ///< a sub- or superscript (the face at kScriptScale)
  float size_px = 12.0f;   ///< em, framebuffer pixels
  glm::vec2 origin{0.0f};  ///< the left end of the baseline, whole pixels
  std::vector<float> x;    ///< per code point of `text`, its glyph's x from origin.x, whole pixels
  float advance = 0.0f;    ///< the run's width
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

}  // namespace rotviz::render::figure
