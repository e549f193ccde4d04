// SPDX-License-Identifier: MIT
#pragma once
/// PDF and EPS through cairo (cairo's PDF surface embeds subsets of the TrueType font with a
/// ToUnicode map, so labels stay searchable text; see docs/design/backends.md for why cairo and
/// not gl2ps). SVG has its own writer (svg_writer.hpp): cairo's SVG turns text into glyph
/// outlines, and an SVG label should be a <text> element.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/image/image.hpp"
#include "rotviz/render/vector/document.hpp"

namespace rotviz::render::vector {

/// The file's bytes. PDF: one page per DrawList; EPS: the first page only (EPS is one page).
/// Throws std::runtime_error with cairo's status when cairo fails.
std::vector<std::uint8_t> write_pdf(const VectorDocument& doc);
std::vector<std::uint8_t> write_eps(const VectorDocument& doc);

/// Page `page` painted by cairo into an RGBA image of the output size × `scale` (straight
/// alpha, row 0 at the top): what a viewer shows, without a file or a viewer — for tests and
/// previews.
image::Image rasterize(const VectorDocument& doc, std::size_t page = 0, double scale = 1.0);

/// The label font (DejaVu Sans) sized as ImGui sizes a font: `line_px` = ascent + descent.
struct LabelFontMetrics {
  float em_px;      ///< the em size that gives this line height
  float ascent_px;  ///< baseline below the top of the line box
};
LabelFontMetrics label_font_metrics(float line_px, TextFont font = TextFont::sans);
/// Advance width of `text` at `em_px`, in the same pixels.
float label_text_width(std::string_view text, float em_px, TextFont font = TextFont::sans);
/// Advance of `text` at `em_px` in the font `file`, and the top of its ink above the baseline.
struct FileTextExtents {
  float advance = 0.0f, ink_top = 0.0f;
};
FileTextExtents file_text_extents(const std::string& file, std::string_view text, float em_px);

/// Per code point of `text`, its advance at `em_px` rounded to a whole pixel: ImGui's
/// pixel-snapped advances (PixelSnapH), so that the panel is laid out as the PNG's.
std::vector<float> snapped_advances(std::string_view text, float em_px, TextFont font);

}  // namespace rotviz::render::vector
