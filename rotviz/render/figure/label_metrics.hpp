// SPDX-License-Identifier: MIT
#pragma once
/// How wide a label's text is: each run measured in the label font's own files by FreeType,
/// unhinted, every glyph's advance rounded to a whole pixel — as the PNG's atlas places glyphs
/// (stb_truetype with pixel snapping) and as the vector files' cairo advances round them. One
/// measurement for both backends, so the label layout (label_layout.hpp) is computed once.
/// Thread-safe (the explorer lays out PNGs and PDFs on several threads).

#include <string>
#include <string_view>

#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/figure/label_text.hpp"

namespace rotviz::render {

/// WORKAROUND(FreeType 2.12.1): throws LabelFontError for an OpenType/CFF file from outside
/// /usr/share (FreeType frees a wild pointer on a corrupt CFF; see refuse_untrusted_cff in gl/):
/// every FreeType reader of label font files (here, font_metrics.cpp) calls it before FT_New_Face.
void refuse_untrusted_cff_file(const std::string& file);

/// `text` of one font file at `em_px`: its advance (the glyphs' rounded advances summed) and the
/// top of its ink above the baseline. A file FreeType cannot open, or an OpenType/CFF file from
/// outside /usr/share (see gl/font.hpp refuse_untrusted_cff), throws LabelFontError.
RunMetrics measure_piece(const std::string& file, std::string_view text, float em_px);

/// A run of `font` (label_text.hpp MeasureRun): its pieces (LabelFont::pieces) measured in order.
RunMetrics measure_run(const LabelFont& font, const LabelRun& run, float em_px);

}  // namespace rotviz::render
