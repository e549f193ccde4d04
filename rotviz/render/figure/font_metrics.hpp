// SPDX-License-Identifier: MIT
#pragma once
/// The one FreeType reader of rotviz/render/figure: how wide text is in the font files the
/// figure's words are set in — the labels (label_layout.hpp) and the panel (panel_layout.hpp),
/// both in the label font (label_font.hpp). Unhinted: the font's own advances, in font units,
/// as a PDF viewer uses them. Each file is opened once for the process (refused first when it is
/// an untrusted CFF file), each glyph read once; thread-safe (the explorer lays out PNGs and PDFs
/// on several threads).

#include <string>
#include <string_view>

#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render::figure {

/// WORKAROUND(FreeType 2.12.1): throws LabelFontError for an OpenType/CFF file from outside
/// /usr/share (FreeType frees a wild pointer on a corrupt CFF; see refuse_untrusted_cff in gl/):
/// called here before FreeType opens a file.
void refuse_untrusted_cff_file(const std::string& file);

/// The advance of `cp` in `file` at `em_px`, in pixels, unrounded (the panel places glyphs at
/// fractional pens); 0 when the file has no glyph for it. Throws LabelFontError naming the file
/// when FreeType cannot open it.
float glyph_advance(const std::string& file, char32_t cp, float em_px);

/// `text` of one font file at `em_px`: its advance, every glyph's advance rounded to a whole
/// pixel — as the PNG's atlas places label glyphs (stb_truetype with pixel snapping) and as the
/// vector files' cairo advances round them — and the top of its ink above the baseline. Throws
/// as glyph_advance does.
RunMetrics measure_piece(const std::string& file, std::string_view text, float em_px);

/// A run of `font` (label_text.hpp MeasureRun): its pieces (LabelFont::pieces) measured in order.
RunMetrics measure_run(const LabelFont& font, const LabelRun& run, float em_px);

}  // namespace rotviz::render::figure
